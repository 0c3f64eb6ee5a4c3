// The fuzz build compiles stb_image and tinygltf from the headers Debian ships, so
// libFuzzer's coverage and the sanitizers see into them (the prebuilt libraries of the
// ordinary build are not linked here). tinygltf includes stb_image itself.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
