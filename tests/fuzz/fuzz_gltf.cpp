// glTF (JSON) and GLB through the loader: the first byte picks which.
#include "fuzz_file.hpp"
#include "prism/scene/gltf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool binary = (data[0] & 1) != 0;
  const auto path = prism::fuzz::writeInput(data + 1, size - 1, binary ? "input.glb" : "input.gltf");
  (void)prism::scene::loadGltf(path, {.maxFileBytes = 1 << 24});
  return 0;
}
