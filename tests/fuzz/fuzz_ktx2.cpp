// KTX 2.0 cubes (Prism's own reader).
#include "fuzz_file.hpp"
#include "prism/image/ktx2.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)prism::loadKtx2Cube(prism::fuzz::writeInput(data, size, "input.ktx2"));
  return 0;
}
