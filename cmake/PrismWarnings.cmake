# Strict warnings for Prism's own targets only (never for dependencies' headers).
# -Wno-missing-field-initializers: `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` is the Vulkan
# idiom (the rest is zero-initialized by the language), and -Wextra flags every use.
# PRISM_WERROR makes warnings errors: on in every preset but release, so a user's release
# build never fails on a newer compiler's new warning while CI still holds the line.
option(PRISM_WERROR "Treat warnings in Prism's own targets as errors" ON)
function(prism_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wno-missing-field-initializers)
  if(PRISM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
