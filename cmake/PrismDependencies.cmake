# Finds every dependency through its installed CMake config and stops at configure
# time with the Debian package to install when one is missing.

macro(prism_require package debian_package)
  find_package(${package} ${ARGN})
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "Prism needs ${package}: install the Debian package '${debian_package}' "
      "(third_party/install-deps.sh installs everything Prism uses).")
  endif()
endmacro()

prism_require(Vulkan libvulkan-dev 1.3 COMPONENTS glslangValidator)
find_program(PRISM_SPIRV_VAL spirv-val)
if(NOT PRISM_SPIRV_VAL)
  message(FATAL_ERROR "Prism needs spirv-val: install the Debian package 'spirv-tools'.")
endif()
prism_require(glm libglm-dev CONFIG)
prism_require(OpenEXR libopenexr-dev CONFIG)
prism_require(ZLIB zlib1g-dev)
# stb_image (PNG, JPEG, HDR in) comes as a library with a pkg-config file.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(stb QUIET IMPORTED_TARGET stb)
endif()
if(NOT TARGET PkgConfig::stb)
  message(FATAL_ERROR "Prism needs stb_image: install the Debian packages 'pkg-config' and 'libstb-dev'.")
endif()
prism_require(TinyGLTF libtinygltf-dev CONFIG)
prism_require(glfw3 libglfw3-dev CONFIG)
# The viewer's UI: Dear ImGui with its GLFW and Vulkan backends, a static library with a
# pkg-config file.
if(PRISM_BUILD_SAMPLES)
  pkg_check_modules(imgui QUIET IMPORTED_TARGET imgui)
  if(NOT TARGET PkgConfig::imgui)
    message(FATAL_ERROR "prism-viewer needs Dear ImGui: install the Debian package 'libimgui-dev'.")
  endif()
endif()
if(PRISM_BUILD_TESTS)
  prism_require(GTest libgtest-dev CONFIG)
  # Golden-image comparison in the tests only: the library does not link it.
  prism_require(OpenImageIO libopenimageio-dev CONFIG)
endif()
if(PRISM_BUILD_BENCHMARKS)
  prism_require(benchmark libbenchmark-dev CONFIG)
endif()

# Debian's OpenImageIO 2.4 exports /usr/include/opencv4 as an include directory even
# though OpenCV is optional; CMake's generate step fails on the missing path.
if(TARGET OpenImageIO::OpenImageIO)
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${property})
    if(dirs)
      list(FILTER dirs EXCLUDE REGEX "opencv4")
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${dirs}")
    endif()
  endforeach()
endif()
