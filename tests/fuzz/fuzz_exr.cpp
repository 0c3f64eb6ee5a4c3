// OpenEXR images and cube environment maps (OpenEXR itself stays prebuilt: not instrumented).
#include "fuzz_file.hpp"
#include "prism/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = prism::fuzz::writeInput(data, size, "input.exr");
  (void)prism::loadImage(path);
  (void)prism::loadExrCube(path);
  return 0;
}
