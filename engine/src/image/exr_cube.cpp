// Cube maps as OpenEXR cube environment maps. OpenEXR lays the faces out top to bottom
// in the order +X, -X, +Y, -Y, +Z, -Z, each with its own in-face orientation (its +X
// face runs mirrored relative to Vulkan's). Rather than hard-coding flips, each EXR
// texel's direction comes from Imf::CubeMap::direction and is turned into Prism's
// (face, s, t) with the spec's table, which makes the mapping an exact permutation.
#include <ImfEnvmap.h>

#include <cmath>
#include <string>
#include <vector>

#include "image/exr_io.hpp"
#include "math/cube_map.hpp"
#include "prism/image.hpp"
#include "prism/try.hpp"

namespace prism {
namespace {

constexpr uint32_t kMaxFaceSize = 16384;

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error{path.string() + ": " + problem};
}

// Where texel (x, y) of OpenEXR face `face` lives in Prism's cube: same face (the enum
// orders agree), texel found from the direction OpenEXR assigns to it.
void prismTexelOf(int face, int x, int y, const Imath::Box2i& window, int size, uint32_t& outX,
                  uint32_t& outY) {
  const Imath::V3f d =
      Imf::CubeMap::direction(Imf::CubeMapFace(face), window, Imath::V2f(float(x), float(y)));
  // Prism's (s, t) on the same face; OpenEXR puts pixel 0 and size-1 at the face edges.
  const glm::vec3 direction(d.x, d.y, d.z);
  float sc = 0, tc = 0, ma = 1;
  switch (face) {
    case 0: sc = -direction.z, tc = -direction.y, ma = direction.x; break;
    case 1: sc = direction.z, tc = -direction.y, ma = -direction.x; break;
    case 2: sc = direction.x, tc = direction.z, ma = direction.y; break;
    case 3: sc = direction.x, tc = -direction.z, ma = -direction.y; break;
    case 4: sc = direction.x, tc = -direction.y, ma = direction.z; break;
    default: sc = -direction.x, tc = -direction.y, ma = -direction.z; break;
  }
  const float edge = float(size - 1);
  outX = uint32_t(std::lround((sc / ma + 1.0f) * 0.5f * edge));
  outY = uint32_t(std::lround((tc / ma + 1.0f) * 0.5f * edge));
}

struct StripLayout {
  Imath::Box2i window;
  int size;
  // For each EXR strip pixel (row-major), the Prism face and texel it holds.
  std::vector<uint32_t> face, x, y;
};

StripLayout layoutFor(int size) {
  StripLayout layout;
  layout.size = size;
  layout.window = Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(size - 1, 6 * size - 1));
  const size_t pixels = size_t(size) * 6 * size;
  layout.face.resize(pixels);
  layout.x.resize(pixels);
  layout.y.resize(pixels);
  for (int face = 0; face < 6; ++face) {
    for (int py = 0; py < size; ++py) {
      for (int px = 0; px < size; ++px) {
        const Imath::V2f strip = Imf::CubeMap::pixelPosition(Imf::CubeMapFace(face), layout.window,
                                                             Imath::V2f(float(px), float(py)));
        const size_t index = size_t(std::lround(strip.y)) * size + size_t(std::lround(strip.x));
        layout.face[index] = uint32_t(face);
        prismTexelOf(face, px, py, layout.window, size, layout.x[index], layout.y[index]);
      }
    }
  }
  return layout;
}

Status checkCube(const std::filesystem::path& path, const CubeRgba32f& cube) {
  if (cube.size == 0 || cube.size > kMaxFaceSize) return fileError(path, "cube face size must be 1.." + std::to_string(kMaxFaceSize));
  for (int face = 0; face < 6; ++face) {
    const ImageRgba32f& image = cube.faces[face];
    if (image.width != cube.size || image.height != cube.size ||
        image.pixels.size() != size_t(cube.size) * cube.size * 4) {
      return fileError(path, "face " + std::to_string(face) + " is " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + ", the cube is " + std::to_string(cube.size));
    }
  }
  return {};
}

}  // namespace

Status writeExrCube(const std::filesystem::path& path, const CubeRgba32f& cube, ExrPixelType pixelType) {
  PRISM_TRY(checkCube(path, cube));
  const int size = int(cube.size);
  const StripLayout layout = layoutFor(size);
  std::vector<float> strip(size_t(size) * 6 * size * 4);
  for (size_t i = 0; i < layout.face.size(); ++i) {
    const float* texel = cube.faces[layout.face[i]].at(layout.x[i], layout.y[i]);
    std::copy(texel, texel + 4, &strip[i * 4]);
  }
  return image::writeExrPixels(path, uint32_t(size), uint32_t(6 * size), strip.data(), pixelType, true);
}

Result<CubeRgba32f> loadExrCube(const std::filesystem::path& path) {
  std::error_code exists;
  if (!std::filesystem::is_regular_file(path, exists)) return fileError(path, "no such file");
  PRISM_TRY_ASSIGN(const image::ExrPixels strip, image::readExr(path, 6 * kMaxFaceSize));
  if (!strip.cubeEnvmap) return fileError(path, "not a cube environment map (no envmap attribute ENVMAP_CUBE)");
  const uint32_t width = strip.width;
  if (width > kMaxFaceSize || strip.height != 6 * width) {
    return fileError(path, "cube map data window is " + std::to_string(width) + "x" +
                               std::to_string(strip.height) + ", expected N x 6N");
  }
  const StripLayout layout = layoutFor(int(width));
  CubeRgba32f cube;
  cube.size = width;
  for (ImageRgba32f& face : cube.faces) face = ImageRgba32f::filled(cube.size, cube.size, 0, 0, 0, 1);
  for (size_t i = 0; i < layout.face.size(); ++i) {
    float* texel = cube.faces[layout.face[i]].at(layout.x[i], layout.y[i]);
    std::copy(&strip.rgba[i * 4], &strip.rgba[i * 4] + 4, texel);
  }
  return cube;
}

}  // namespace prism
