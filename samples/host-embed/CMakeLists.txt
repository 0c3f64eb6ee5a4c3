# host-embed builds on its own, against an installed Prism (that is the point of it):
#   cmake -S samples/host-embed -B build/host-embed -DCMAKE_PREFIX_PATH=<Prism's install prefix>
# ctest builds and runs it so (tests/consumer).
cmake_minimum_required(VERSION 3.25)
project(PrismHostEmbed LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Prism 0.1 CONFIG REQUIRED)
find_package(Vulkan 1.3 REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)  # the host reads its own glTF

add_executable(host-embed main.cpp host_device.cpp host_scene.cpp)
target_link_libraries(host-embed PRIVATE Prism::prism Vulkan::Vulkan TinyGLTF::TinyGLTF)
target_compile_options(host-embed PRIVATE -Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers)
