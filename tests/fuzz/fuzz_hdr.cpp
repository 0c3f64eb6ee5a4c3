// Radiance HDR (Prism's own decoder, engine/src/image/radiance_hdr.cpp).
#include "fuzz_file.hpp"
#include "prism/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)prism::loadImage(prism::fuzz::writeInput(data, size, "input.hdr"));
  return 0;
}
