// Cube maps as OpenEXR cube environment maps. OpenEXR lays the faces out top to bottom
// in the order +X, -X, +Y, -Y, +Z, -Z, each with its own in-face orientation, and puts a
// face's pixel 0 and pixel N-1 on its edges (Imf::CubeMap::direction), where Vulkan's
// texel centres sit half a texel inside. So a file is a resample, not a permutation:
// each EXR pixel holds Prism's cube sampled (bilinearly, across faces at the edges) at
// OpenEXR's own direction for it, and reading samples the file's faces (bilinearly
// between their edge-inclusive pixels) at the direction of each Vulkan texel centre. On
// a 2 x 2 face OpenEXR's pixels are the cube's corners; a 1 x 1 face is its centre either
// way. A write-read round trip is therefore a (slight) blur, not an identity.
#include <ImfEnvmap.h>

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "image/exr_io.hpp"
#include "image/input_file.hpp"
#include "math/cube_map.hpp"
#include "prism/image.hpp"
#include "prism/try.hpp"

namespace prism {
namespace {

constexpr uint32_t kMaxFaceSize = 16384;

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error{path.string() + ": " + problem};
}

Imath::Box2i stripWindow(int size) { return Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(size - 1, 6 * size - 1)); }

// Index into the N x 6N strip of pixel (px, py) of OpenEXR face `face`.
size_t stripIndex(int face, int px, int py, int size) {
  const Imath::V2f at =
      Imf::CubeMap::pixelPosition(Imf::CubeMapFace(face), stripWindow(size), Imath::V2f(float(px), float(py)));
  return size_t(std::lround(at.y)) * size_t(size) + size_t(std::lround(at.x));
}

glm::vec4 load(const CubeRgba32f& cube, int face, int x, int y) {
  const float* p = cube.faces[face].at(uint32_t(x), uint32_t(y));
  return {p[0], p[1], p[2], p[3]};
}

// Texel (x, y) of `face`, where x or y may be one texel past the face: the neighbouring
// face's texel there, and at a corner (where three faces meet) the mean of the three.
glm::vec4 seamlessTexel(const CubeRgba32f& cube, int face, int x, int y) {
  const int n = int(cube.size);
  const bool inX = x >= 0 && x < n, inY = y >= 0 && y < n;
  if (inX && inY) return load(cube, face, x, y);
  const int cx = std::clamp(x, 0, n - 1), cy = std::clamp(y, 0, n - 1);
  if (!inX && !inY) {
    return (load(cube, face, cx, cy) + seamlessTexel(cube, face, x, cy) + seamlessTexel(cube, face, cx, y)) / 3.0f;
  }
  // The texel centre on the face's extended plane, looked up on the face it falls on.
  const glm::vec3 d = math::directionFromCubeCoord({math::CubeFace(face), (x + 0.5f) / n, (y + 0.5f) / n});
  const math::CubeCoord c = math::cubeCoordFromDirection(d);
  return load(cube, int(c.face), std::clamp(int(c.s * n), 0, n - 1), std::clamp(int(c.t * n), 0, n - 1));
}

// Bilinear between Vulkan texel centres, seamless across edges.
glm::vec4 sampleCube(const CubeRgba32f& cube, const glm::vec3& direction) {
  const math::CubeCoord c = math::cubeCoordFromDirection(direction);
  const float u = c.s * float(cube.size) - 0.5f, v = c.t * float(cube.size) - 0.5f;
  const int x = int(std::floor(u)), y = int(std::floor(v));
  const float fx = u - float(x), fy = v - float(y);
  const int face = int(c.face);
  return (seamlessTexel(cube, face, x, y) * (1 - fx) + seamlessTexel(cube, face, x + 1, y) * fx) * (1 - fy) +
         (seamlessTexel(cube, face, x, y + 1) * (1 - fx) + seamlessTexel(cube, face, x + 1, y + 1) * fx) * fy;
}

// Bilinear within one OpenEXR face of the strip at a position in its edge-inclusive
// pixel grid.
glm::vec4 sampleStripFace(const std::vector<float>& strip, int size, int face, const Imath::V2f& position) {
  const float u = std::clamp(position.x, 0.0f, float(size - 1)), v = std::clamp(position.y, 0.0f, float(size - 1));
  const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
  const int x1 = std::min(x0 + 1, size - 1), y1 = std::min(y0 + 1, size - 1);
  const float fx = u - float(x0), fy = v - float(y0);
  auto at = [&](int x, int y) {
    const float* p = &strip[stripIndex(face, x, y, size) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]);
  };
  return (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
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
  std::vector<float> strip(size_t(size) * 6 * size * 4);
  for (int face = 0; face < 6; ++face) {
    for (int py = 0; py < size; ++py) {
      for (int px = 0; px < size; ++px) {
        const Imath::V3f d = Imf::CubeMap::direction(Imf::CubeMapFace(face), stripWindow(size),
                                                     Imath::V2f(float(px), float(py)));
        const glm::vec4 value = sampleCube(cube, glm::vec3(d.x, d.y, d.z));
        std::copy(&value[0], &value[0] + 4, &strip[stripIndex(face, px, py, size) * 4]);
      }
    }
  }
  return image::writeExrPixels(path, uint32_t(size), uint32_t(6 * size), strip.data(), pixelType, true);
}

Result<CubeRgba32f> loadExrCube(const std::filesystem::path& path) {
  if (const std::string problem = image::inputFileProblem(path); !problem.empty())
    return fileError(path, problem);
  PRISM_TRY_ASSIGN(const image::ExrPixels strip, image::readExr(path, 6 * kMaxFaceSize));
  if (!strip.cubeEnvmap) return fileError(path, "not a cube environment map (no envmap attribute ENVMAP_CUBE)");
  const uint32_t width = strip.width;
  if (width > kMaxFaceSize || strip.height != 6 * width) {
    return fileError(path, "cube map data window is " + std::to_string(width) + "x" +
                               std::to_string(strip.height) + ", expected N x 6N");
  }
  const int size = int(width);
  CubeRgba32f cube;
  cube.size = width;
  for (uint32_t face = 0; face < 6; ++face) {
    cube.faces[face] = ImageRgba32f::filled(cube.size, cube.size, 0, 0, 0, 1);
    for (uint32_t y = 0; y < cube.size; ++y) {
      for (uint32_t x = 0; x < cube.size; ++x) {
        const glm::vec3 d = math::cubeTexelDirection(math::CubeFace(face), x, y, cube.size);
        Imf::CubeMapFace exrFace;
        Imath::V2f position;
        Imf::CubeMap::faceAndPixelPosition(Imath::V3f(d.x, d.y, d.z), stripWindow(size), exrFace, position);
        const glm::vec4 value = sampleStripFace(strip.rgba, size, int(exrFace), position);
        std::copy(&value[0], &value[0] + 4, cube.faces[face].at(x, y));
      }
    }
  }
  return cube;
}

}  // namespace prism
