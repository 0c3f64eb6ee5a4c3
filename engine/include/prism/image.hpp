// Image files in and out: linear float RGBA in memory, whatever is on disk.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "prism/result.hpp"

namespace prism {

// Linear, scene-referred RGBA, rows top to bottom, 4 floats a pixel; alpha is straight
// (colour is not premultiplied), as PNG stores it.
struct ImageRgba32f {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> pixels;

  static ImageRgba32f filled(uint32_t width, uint32_t height, float r, float g, float b, float a = 1.0f);
  float* at(uint32_t x, uint32_t y) { return &pixels[(size_t(y) * width + x) * 4]; }
  const float* at(uint32_t x, uint32_t y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

// Loads HDR, EXR (linear as stored), PNG and JPG (8/16-bit sRGB-encoded, decoded to
// linear). Grey and grey+alpha expand to RGBA; missing alpha is 1.
Result<ImageRgba32f> loadImage(const std::filesystem::path& path);

// The screen every file Prism reads goes through, for a host's or tool's own inputs too:
// a regular file (a FIFO, device or folder is refused, never waited on), read whole, an
// I/O error or an empty file named.
Result<std::vector<uint8_t>> readInputFile(const std::filesystem::path& path);

enum class ExrPixelType { Half, Float };

// Writes are atomic: to an unnamed temporary file beside the target, renamed on success,
// so a failed or killed write leaves no partial file (image/atomic_write.hpp).
// Why a file cannot be written at `path` (its folder missing, its name too long for it);
// empty when it can. Tools check their outputs with it before the work.
std::string outputFileProblem(const std::filesystem::path& path);
Status writeExr(const std::filesystem::path& path, const ImageRgba32f& image,
                ExrPixelType pixelType = ExrPixelType::Half);
// 8-bit, sRGB-encoded (linear values are clamped to [0, 1] first), with alpha.
Status writePng(const std::filesystem::path& path, const ImageRgba32f& image);

// A cube's six faces in Prism's (Vulkan) convention: faces[i] is array layer i
// (+X, -X, +Y, -Y, +Z, -Z), each `size` x `size`, rows top to bottom (t down, s right).
struct CubeRgba32f {
  uint32_t size = 0;
  ImageRgba32f faces[6];
};

// OpenEXR cube environment maps (envmap attribute ENVMAP_CUBE, one N x 6N strip in
// OpenEXR's own face layout and orientation, readable by other EXR tools) in OpenEXR's
// own convention: a face's pixel 0 and N-1 lie on its edges (Imf::CubeMap::direction),
// where Vulkan's texel centres are half a texel inside. Writing samples the cube at each
// pixel's OpenEXR direction (bilinear, across faces at edges and corners), reading
// samples the file at each Vulkan texel centre: a round trip is a resample, not exact.
Status writeExrCube(const std::filesystem::path& path, const CubeRgba32f& cube,
                    ExrPixelType pixelType = ExrPixelType::Half);
Result<CubeRgba32f> loadExrCube(const std::filesystem::path& path);

// The sRGB transfer function, IEC 61966-2-1.
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

}  // namespace prism
