// Cube maps as OpenEXR cube environment maps. OpenEXR lays the faces out top to bottom
// in the order +X, -X, +Y, -Y, +Z, -Z, each with its own in-face orientation (its +X
// face runs mirrored relative to Vulkan's). Rather than hard-coding flips, each EXR
// texel's direction comes from Imf::CubeMap::direction and is turned into Prism's
// (face, s, t) with the spec's table, which makes the mapping an exact permutation.
#include <ImfChannelList.h>
#include <ImfEnvmap.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <half.h>

#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include "image/atomic_write.hpp"
#include "math/cube_map.hpp"
#include "prism/image.hpp"
#include "try.hpp"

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

// RGBA slices over interleaved texels of type T (float, or half: OpenEXR converts on
// read but not on write, so written data must already have the file's type).
template <typename T>
void insertSlices(Imf::FrameBuffer& frameBuffer, Imf::PixelType type, T* pixels, int width) {
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    frameBuffer.insert(names[c], Imf::Slice(type, reinterpret_cast<char*>(pixels + c), sizeof(T) * 4,
                                            sizeof(T) * 4 * size_t(width), 1, 1, c == 3 ? 1.0 : 0.0));
  }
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
  return image::writeAtomically(path, [&](const std::filesystem::path& temporary) -> Status {
    try {
      Imf::Header header(size, 6 * size);
      const Imf::PixelType type = pixelType == ExrPixelType::Half ? Imf::HALF : Imf::FLOAT;
      for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(type));
      header.compression() = Imf::ZIP_COMPRESSION;
      Imf::addEnvmap(header, Imf::ENVMAP_CUBE);
      Imf::OutputFile file(temporary.string().c_str(), header);
      Imf::FrameBuffer frameBuffer;
      std::vector<half> halves;
      if (type == Imf::HALF) {
        halves.assign(strip.begin(), strip.end());
        insertSlices(frameBuffer, Imf::HALF, halves.data(), size);
      } else {
        insertSlices(frameBuffer, Imf::FLOAT, strip.data(), size);
      }
      file.setFrameBuffer(frameBuffer);
      file.writePixels(6 * size);
    } catch (const std::exception& error) {
      return fileError(path, std::string("cannot write cube map: ") + error.what());
    }
    return {};
  });
}

Result<CubeRgba32f> loadExrCube(const std::filesystem::path& path) {
  std::error_code exists;
  if (!std::filesystem::is_regular_file(path, exists)) return fileError(path, "no such file");
  try {
    Imf::InputFile file(path.string().c_str());
    const Imf::Header& header = file.header();
    if (!Imf::hasEnvmap(header) || Imf::envmap(header) != Imf::ENVMAP_CUBE) {
      return fileError(path, "not a cube environment map (no envmap attribute ENVMAP_CUBE)");
    }
    const Imath::Box2i window = header.dataWindow();
    const int width = window.max.x - window.min.x + 1;
    const int height = window.max.y - window.min.y + 1;
    if (width <= 0 || uint32_t(width) > kMaxFaceSize || height != 6 * width) {
      return fileError(path, "cube map data window is " + std::to_string(width) + "x" + std::to_string(height) +
                                 ", expected N x 6N");
    }
    std::vector<float> strip(size_t(width) * height * 4);
    Imf::FrameBuffer frameBuffer;
    // Slices are addressed in data-window coordinates: shift the base to the window's origin.
    float* origin = strip.data() - (ptrdiff_t(window.min.y) * width + window.min.x) * 4;
    insertSlices(frameBuffer, Imf::FLOAT, origin, width);
    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);

    const StripLayout layout = layoutFor(width);
    CubeRgba32f cube;
    cube.size = uint32_t(width);
    for (ImageRgba32f& face : cube.faces) face = ImageRgba32f::filled(cube.size, cube.size, 0, 0, 0, 1);
    for (size_t i = 0; i < layout.face.size(); ++i) {
      float* texel = cube.faces[layout.face[i]].at(layout.x[i], layout.y[i]);
      std::copy(&strip[i * 4], &strip[i * 4] + 4, texel);
    }
    return cube;
  } catch (const std::exception& error) {
    return fileError(path, std::string("cannot read cube map: ") + error.what());
  }
}

}  // namespace prism
