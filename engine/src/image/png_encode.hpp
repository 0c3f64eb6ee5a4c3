// PNG encoding of 8-bit RGBA with zlib (PNG spec, ISO/IEC 15948): one IDAT, the Sub
// filter on every row. stb_image_write's own deflate took most of prism-bake's file
// writing time; zlib at level 6 is several times faster and compresses better.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "prism/result.hpp"

namespace prism::image {

// `rgba`: width * height * 4 bytes, rows top to bottom.
Result<std::vector<uint8_t>> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba);

}  // namespace prism::image
