// KTX 2.0 cube maps with full mip chains, written RGBA32F (VK_FORMAT_R32G32B32A32_SFLOAT:
// a sun past half-float's 65,504 stays finite), read RGBA32F or RGBA16F, no
// supercompression: Prism's own writer and reader (libktx is not packaged here).
// Layout per the KTX 2.0 spec: identifier, header (faceCount 6, levelCount N), level
// index (level 0 first), a basic data format descriptor (RGBSDA, linear, 4 float
// samples), key/value data (KTXwriter, KTXorientation "rd"), then the levels from the
// smallest to the largest, each 8-byte aligned, faces +X,-X,+Y,-Y,+Z,-Z, rows top down.
#pragma once

#include <filesystem>
#include <vector>

#include "prism/image.hpp"

namespace prism {

// levels[0] is the largest; level i must be max(1, size >> i) wide. Written atomically.
Status writeKtx2Cube(const std::filesystem::path& path, const std::vector<CubeRgba32f>& levels);
Result<std::vector<CubeRgba32f>> loadKtx2Cube(const std::filesystem::path& path);

}  // namespace prism
