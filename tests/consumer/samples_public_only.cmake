# ctest samples.public_only: the samples build on the public API alone. No file under
# samples/ names prism_internal, and none includes a header that lives in engine/src.
#
#   cmake -DSOURCE_DIR=<Prism's source tree> -P samples_public_only.cmake
cmake_minimum_required(VERSION 3.25)

file(GLOB_RECURSE files "${SOURCE_DIR}/samples/*")
set(problems "")
foreach(file IN LISTS files)
  file(STRINGS "${file}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "prism_internal")
      list(APPEND problems "${file}: names prism_internal")
    endif()
    if(line MATCHES "^#include \"([^\"]+)\"")
      set(header "${CMAKE_MATCH_1}")  # a new if(): its arguments expand before it matches
      if(EXISTS "${SOURCE_DIR}/engine/src/${header}")
        list(APPEND problems "${file}: includes engine/src/${header}")
      endif()
    endif()
  endforeach()
endforeach()
if(problems)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "samples reach past the public API:\n  ${text}")
endif()
list(LENGTH files count)
message("samples: ${count} files, public API only")
