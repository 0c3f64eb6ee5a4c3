# ASan + UBSan for the whole build when PRISM_SANITIZE is on (the asan preset, run in CI).
#
# Suppressions, and why: none for ASan or UBSan. LeakSanitizer runs on the CPU suites only
# (unit label, the fuzz corpus replays): lavapipe's LLVM JIT, the loader and the validation
# layer keep allocations until exit and are unloaded by vkDestroyInstance, so their frames
# cannot even be named for a suppression. GPU processes run with detect_leaks=0; what
# Prism allocates on a Vulkan context is counted through VkAllocationCallbacks instead
# (tests/gpu/context_lifetime_test.cpp).
if(PRISM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports libstdc++'s own <regex> as maybe-uninitialized under the sanitizers'
  # instrumentation (false positives); the ordinary builds keep the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# A sanitized Prism's static libraries need the sanitizer runtimes wherever they are
# linked, an installed package's consumers too.
function(prism_sanitizer_interface target)
  if(PRISM_SANITIZE)
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()
