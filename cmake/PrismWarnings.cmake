# Strict warnings for Prism's own targets only (never for dependencies' headers).
# -Wno-missing-field-initializers: `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` is the Vulkan
# idiom (the rest is zero-initialized by the language), and -Wextra flags every use.
function(prism_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow
                                           -Wnon-virtual-dtor -Wno-missing-field-initializers)
endfunction()
