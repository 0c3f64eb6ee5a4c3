// The one door every PNG and JPEG Prism decodes goes through, whatever the path (an --env
// file, a glTF texture from a file, a GLB chunk or a data uri): the end-of-file check,
// stb_input_screen's structural screens, the size limits (image_limits.hpp) read from the
// header before anything is allocated, then stb_image. glTF textures once skipped it: a
// 261 KB PNG of 16384^2 zeros reached 10.5 GB, a 1 KB JPEG decoded for 26 s.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image_limits.hpp"
#include "prism/result.hpp"

namespace prism::image {

struct StbPixels {
  int width = 0, height = 0;
  int channels = 0;            // as stored: 1 grey .. 4 RGBA
  int bits = 8;                // 8 or 16 a channel
  std::vector<uint8_t> bytes;  // row-major, channels x bits / 8 a pixel
};

// Decodes `bytes` (PNG or JPEG) as stored; an error saying why not (no file name: the
// caller names the image). `pixelBudget`, when given, is what is left of a budget shared
// by several images (a glTF's textures): the image's pixels are taken from it, and an
// image past it is refused before it is decoded.
Result<StbPixels> decodePngOrJpeg(std::vector<uint8_t> bytes, uint64_t* pixelBudget = nullptr);

}  // namespace prism::image
