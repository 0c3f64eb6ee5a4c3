// PNG and JPEG through stb_image (instrumented in the fuzz build, fuzz_implementations.cpp).
#include "fuzz_file.hpp"
#include "prism/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)prism::loadImage(prism::fuzz::writeInput(data, size, "input.png"));
  return 0;
}
