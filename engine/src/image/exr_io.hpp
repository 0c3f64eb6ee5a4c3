// OpenEXR reading and writing of interleaved float RGBA, shared by the 2D image and the
// cube-map paths. Errors name the file; writes are atomic (write, then rename).
#pragma once

#include <filesystem>
#include <vector>

#include "image/image_limits.hpp"
#include "prism/image.hpp"

namespace prism::image {

struct ExrPixels {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // row-major, top row first
  bool cubeEnvmap = false;  // the header says envmap = ENVMAP_CUBE
};

// True when the file starts with OpenEXR's magic number.
bool isExrFile(const std::filesystem::path& path);

// R, G, B (or Y as grey) and A (1 when absent), whatever their stored type.
Result<ExrPixels> readExr(const std::filesystem::path& path, uint32_t maxDimension);

Status writeExrPixels(const std::filesystem::path& path, uint32_t width, uint32_t height, const float* rgba,
                      ExrPixelType pixelType, bool cubeEnvmap);

}  // namespace prism::image
