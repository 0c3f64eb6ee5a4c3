# ASan + UBSan for the whole build when PRISM_SANITIZE is on (the asan preset).
if(PRISM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# A sanitized Prism's static libraries need the sanitizer runtimes wherever they are
# linked, an installed package's consumers too.
function(prism_sanitizer_interface target)
  if(PRISM_SANITIZE)
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()
