#include "image/exr_io.hpp"

#include <ImfChannelList.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfVersion.h>
#include <half.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <string>

#include "image/atomic_write.hpp"
#include "image/exr_header_screen.hpp"
#include "prism/image/radiance_policy.hpp"

namespace prism::image {
namespace {

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error{path.string() + ": " + problem};
}

// RGBA slices over interleaved texels of type T (float, or half: OpenEXR converts on
// read but not on write, so written data must already have the file's type). `names`
// lets a grey file's Y land in R; an empty name leaves its channel to the caller (OpenEXR
// refuses a slice without a name: a grey file once failed to read).
// `pixels` is an address, not a pointer into them: a data window's origin shifts it
// anywhere (a pointer shifted outside its object is undefined behaviour; found by the
// fuzzer with a window near -2^31), and OpenEXR adds the window's coordinates back.
template <typename T>
void insertSlices(Imf::FrameBuffer& frameBuffer, Imf::PixelType type, uintptr_t pixels, size_t width,
                  const char* const (&names)[4]) {
  for (int c = 0; c < 4; ++c) {
    if (names[c][0] == '\0') continue;
    frameBuffer.insert(names[c], Imf::Slice(type, reinterpret_cast<char*>(pixels + c * sizeof(T)),
                                            sizeof(T) * 4, sizeof(T) * 4 * width, 1, 1, c == 3 ? 1.0 : 0.0));
  }
}

// The address of the data window's origin: pixel (0, 0) of the file's coordinates.
uintptr_t windowOrigin(const void* pixels, const Imath::Box2i& window, int64_t width, size_t texelBytes) {
  const int64_t texels = int64_t(window.min.y) * width + window.min.x;
  return reinterpret_cast<uintptr_t>(pixels) - uintptr_t(texels) * texelBytes;
}

constexpr const char* kRgba[4] = {"R", "G", "B", "A"};

}  // namespace

bool isExrFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  char magic[4] = {};
  return file.read(magic, 4) && Imf::isImfMagic(magic);
}

Result<ExrPixels> readExr(const std::filesystem::path& path, uint32_t maxDimension) {
  if (const std::string corrupt = corruptExrHeader(path); !corrupt.empty()) return fileError(path, corrupt);
  try {
    Imf::InputFile file(path.string().c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const int64_t width = int64_t(window.max.x) - window.min.x + 1;
    const int64_t height = int64_t(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0 || width > maxDimension || height > maxDimension ||
        uint64_t(width) * uint64_t(height) > kMaxImagePixels) {
      return fileError(path, "unsupported size " + std::to_string(width) + "x" + std::to_string(height));
    }
    const Imf::ChannelList& channels = header.channels();
    const bool grey = !channels.findChannel("R") && channels.findChannel("Y");
    if (!grey && !channels.findChannel("R") && !channels.findChannel("G") && !channels.findChannel("B")) {
      return fileError(path, "no R, G, B or Y channel");
    }
    ExrPixels pixels;
    pixels.width = uint32_t(width);
    pixels.height = uint32_t(height);
    pixels.cubeEnvmap = Imf::hasEnvmap(header) && Imf::envmap(header) == Imf::ENVMAP_CUBE;
    // Reserved, then filled band by band: memory is touched only as the file proves to
    // hold the rows (a tiny corrupt file claiming 2^27 pixels fails in its first band,
    // not after zeroing 2 GiB). Within the reservation the data never moves.
    pixels.rgba.reserve(size_t(width) * size_t(height) * 4);
    Imf::FrameBuffer frameBuffer;
    // Slices are addressed in data-window coordinates: shift the base to the window's origin.
    const uintptr_t origin = windowOrigin(pixels.rgba.data(), window, width, 4 * sizeof(float));
    constexpr const char* kGrey[4] = {"Y", "", "", "A"};
    insertSlices<float>(frameBuffer, Imf::FLOAT, origin, size_t(width), grey ? kGrey : kRgba);
    file.setFrameBuffer(frameBuffer);
    constexpr int64_t kBandRows = 64;
    for (int64_t first = window.min.y; first <= window.max.y; first += kBandRows) {
      const int64_t last = std::min<int64_t>(first + kBandRows - 1, window.max.y);
      pixels.rgba.resize(size_t(last - window.min.y + 1) * size_t(width) * 4);
      file.readPixels(int(first), int(last));
    }
    if (grey) {
      for (size_t i = 0; i < pixels.rgba.size(); i += 4)
        pixels.rgba[i + 1] = pixels.rgba[i + 2] = pixels.rgba[i];
    }
    return pixels;
  } catch (const std::exception& error) {
    return fileError(path, std::string("cannot read OpenEXR file: ") + error.what());
  }
}

Status writeExrPixels(const std::filesystem::path& path, uint32_t width, uint32_t height, const float* rgba,
                      ExrPixelType pixelType, bool cubeEnvmap) {
  const size_t count = size_t(width) * height * 4;
  if (const size_t bad = countNonFinite(rgba, count); bad > 0)
    return fileError(path, std::to_string(bad) + " NaN or infinite values: not written");
  if (pixelType == ExrPixelType::Half) {
    for (size_t i = 0; i < count; ++i) {
      if (std::abs(rgba[i]) > 65504.0f)
        return fileError(path, "a value of " + std::to_string(rgba[i]) + " is past half-float: not written");
    }
  }
  return writeAtomically(path, [&](const std::filesystem::path& temporary) -> Status {
    try {
      Imf::Header header(static_cast<int>(width), static_cast<int>(height));
      const Imf::PixelType type = pixelType == ExrPixelType::Half ? Imf::HALF : Imf::FLOAT;
      for (const char* name : kRgba) header.channels().insert(name, Imf::Channel(type));
      header.compression() = Imf::ZIP_COMPRESSION;
      header.zipCompressionLevel() = 1;  // a third faster to write than the default 4, files ~5-25% larger
      if (cubeEnvmap) Imf::addEnvmap(header, Imf::ENVMAP_CUBE);
      Imf::OutputFile file(temporary.string().c_str(), header);
      Imf::FrameBuffer frameBuffer;
      std::vector<half> halves;
      std::vector<float> floats;
      if (type == Imf::HALF) {
        halves.assign(rgba, rgba + count);
        insertSlices<half>(frameBuffer, Imf::HALF, reinterpret_cast<uintptr_t>(halves.data()), width, kRgba);
      } else {
        floats.assign(rgba, rgba + count);  // Slice wants a mutable base
        insertSlices<float>(frameBuffer, Imf::FLOAT, reinterpret_cast<uintptr_t>(floats.data()), width,
                            kRgba);
      }
      file.setFrameBuffer(frameBuffer);
      file.writePixels(int(height));
    } catch (const std::exception& error) {
      return fileError(path, std::string("cannot write OpenEXR file: ") + error.what());
    }
    return {};
  });
}

}  // namespace prism::image
