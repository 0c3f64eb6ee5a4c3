#include "prism/image/cube_faces.hpp"

#include <string>

#include "prism/try.hpp"

namespace prism {

Result<CubeRgba32f> cubeFromFaces(std::array<ImageRgba32f, 6> faces,
                                  const std::array<std::string, 6>& names) {
  static constexpr const char* kFaceNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  CubeRgba32f cube;
  cube.size = faces[0].width;
  for (int face = 0; face < 6; ++face) {
    const ImageRgba32f& image = faces[face];
    const std::string label = names[face] + " (" + kFaceNames[face] + " face)";
    if (image.width == 0 || image.width != image.height) {
      return Error{label + ": a cube face must be square, this one is " + std::to_string(image.width) + "x" +
                   std::to_string(image.height)};
    }
    if (image.width != cube.size) {
      return Error{label + ": is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   ", but " + names[0] + " (+X face) is " + std::to_string(cube.size) + "x" +
                   std::to_string(cube.size)};
    }
    cube.faces[face] = std::move(faces[face]);
  }
  return cube;
}

Result<CubeRgba32f> loadCubeFaces(const std::array<std::filesystem::path, 6>& paths) {
  std::array<ImageRgba32f, 6> faces;
  std::array<std::string, 6> names;
  for (int face = 0; face < 6; ++face) {
    PRISM_TRY_ASSIGN(faces[face], loadImage(paths[face]));
    names[face] = paths[face].string();
  }
  return cubeFromFaces(std::move(faces), names);
}

namespace {
float tonemap(float value) { return value <= 0.0f ? 0.0f : value / (1.0f + value); }

void blit(const ImageRgba32f& face, ImageRgba32f& target, uint32_t atX, uint32_t atY, uint32_t size) {
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      const float* source = face.at(x * face.width / size, y * face.height / size);
      float* out = target.at(atX + x, atY + y);
      for (int c = 0; c < 3; ++c) out[c] = tonemap(source[c]);
      out[3] = 1.0f;
    }
  }
}
}  // namespace

ImageRgba32f cubeCrossPreview(const CubeRgba32f& cube) {
  const uint32_t n = cube.size;
  ImageRgba32f cross = ImageRgba32f::filled(4 * n, 3 * n, 0, 0, 0, 0);
  blit(cube.faces[2], cross, n, 0, n);      // +Y
  blit(cube.faces[1], cross, 0, n, n);      // -X
  blit(cube.faces[4], cross, n, n, n);      // +Z
  blit(cube.faces[0], cross, 2 * n, n, n);  // +X
  blit(cube.faces[5], cross, 3 * n, n, n);  // -Z
  blit(cube.faces[3], cross, n, 2 * n, n);  // -Y
  return cross;
}

ImageRgba32f levelStripPreview(const std::vector<CubeRgba32f>& levels) {
  if (levels.empty()) return {};
  const uint32_t n = levels[0].size;
  ImageRgba32f strip = ImageRgba32f::filled(n * uint32_t(levels.size()), n, 0, 0, 0, 1);
  for (size_t level = 0; level < levels.size(); ++level)
    blit(levels[level].faces[4], strip, uint32_t(level) * n, 0, n);
  return strip;
}

}  // namespace prism
