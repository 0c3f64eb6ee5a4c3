// Image files as linear float RGBA: OpenEXR through OpenEXR, Radiance HDR through
// radiance_hdr, PNG and JPEG in through stb_image, PNG out through zlib (png_encode).
// (Not OpenImageIO: Debian's build links ~260 libraries whose symbol binding adds ~0.2 s
// to the start of every process that links it, a host engine's included.)
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>
#include <string>

#include "image/atomic_write.hpp"
#include "image/exr_io.hpp"
#include "image/input_file.hpp"
#include "image/png_encode.hpp"
#include "image/radiance_hdr.hpp"
#include "image/screened_decode.hpp"
#include "prism/image.hpp"
#include "prism/try.hpp"

namespace prism {
namespace {

using image::kMaxDimension;

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error{path.string() + ": " + problem};
}

Status checkWritable(const std::filesystem::path& path, const ImageRgba32f& image) {
  if (image.width == 0 || image.height == 0) return fileError(path, "cannot write an empty image");
  if (image.pixels.size() != size_t(image.width) * image.height * 4) {
    return fileError(path, "pixel buffer holds " + std::to_string(image.pixels.size()) + " floats, " +
                               std::to_string(image.width) + "x" + std::to_string(image.height) +
                               " RGBA needs " + std::to_string(size_t(image.width) * image.height * 4));
  }
  return {};
}

// Decodes PNG or JPEG through the screen every decode takes: 16 or 8 bits (sRGB colour,
// linear alpha).
Result<ImageRgba32f> decodeWithStb(const std::filesystem::path& path, std::vector<stbi_uc> bytes) {
  auto pixels = image::decodePngOrJpeg(std::move(bytes));
  if (!pixels) return fileError(path, pixels.error().message);
  const int width = pixels->width, height = pixels->height, channels = pixels->channels;
  const bool sixteen = pixels->bits == 16;
  const void* decoded = pixels->bytes.data();
  auto stored = [&](size_t index) -> float {
    if (sixteen) return static_cast<const stbi_us*>(decoded)[index] / 65535.0f;
    return static_cast<const stbi_uc*>(decoded)[index] / 255.0f;
  };
  auto colour = [&](size_t index) { return srgbToLinear(stored(index)); };
  ImageRgba32f image{uint32_t(width), uint32_t(height), std::vector<float>(size_t(width) * height * 4)};
  for (size_t pixel = 0; pixel < size_t(width) * height; ++pixel) {
    const size_t source = pixel * channels;
    float* target = &image.pixels[pixel * 4];
    if (channels <= 2) {  // grey, grey + alpha
      target[0] = target[1] = target[2] = colour(source);
      target[3] = channels == 2 ? stored(source + 1) : 1.0f;
    } else {
      for (int c = 0; c < 3; ++c) target[c] = colour(source + c);
      target[3] = channels >= 4 ? stored(source + 3) : 1.0f;  // alpha is never sRGB-encoded
    }
  }
  return image;
}

}  // namespace

ImageRgba32f ImageRgba32f::filled(uint32_t width, uint32_t height, float r, float g, float b, float a) {
  ImageRgba32f image{width, height, std::vector<float>(size_t(width) * height * 4)};
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = r;
    image.pixels[i + 1] = g;
    image.pixels[i + 2] = b;
    image.pixels[i + 3] = a;
  }
  return image;
}

float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
  return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

namespace {

Result<ImageRgba32f> loadImageOrThrow(const std::filesystem::path& path) {
  if (const std::string problem = image::inputFileProblem(path); !problem.empty())
    return fileError(path, problem);
  if (image::isExrFile(path)) {
    PRISM_TRY_ASSIGN(image::ExrPixels exr, image::readExr(path, kMaxDimension));
    if (exr.cubeEnvmap) {
      return fileError(path,
                       "is a cube environment map (envmap ENVMAP_CUBE, as a bake's environment.exr), not "
                       "an equirect or sphere-map image: read it with loadExrCube");
    }
    return ImageRgba32f{exr.width, exr.height, std::move(exr.rgba)};
  }
  PRISM_TRY_ASSIGN(std::vector<stbi_uc> bytes, image::readInputFile(path));
  if (image::looksLikeRadianceHdr(bytes)) {
    auto decoded = image::decodeRadianceHdr(bytes, kMaxDimension);
    if (!decoded) return fileError(path, decoded.error().message);
    return decoded;
  }
  return decodeWithStb(path, std::move(bytes));
}

}  // namespace

Result<ImageRgba32f> loadImage(const std::filesystem::path& path) {
  try {  // no exception crosses the API: an allocation under a memory limit is an error
    return loadImageOrThrow(path);
  } catch (const std::bad_alloc&) {
    return fileError(path, "out of memory holding its pixels as float RGBA");
  }
}

std::string outputFileProblem(const std::filesystem::path& path) { return image::outputPathProblem(path); }

Result<std::vector<uint8_t>> readInputFile(const std::filesystem::path& path) {
  return image::readInputFile(path);
}

Status writeExr(const std::filesystem::path& path, const ImageRgba32f& image, ExrPixelType pixelType) {
  PRISM_TRY(checkWritable(path, image));
  return image::writeExrPixels(path, image.width, image.height, image.pixels.data(), pixelType, false);
}

Status writePng(const std::filesystem::path& path, const ImageRgba32f& image) {
  PRISM_TRY(checkWritable(path, image));
  // sRGB code i + 1 starts where linearToSrgb(v) * 255 reaches i + 0.5: a search over
  // these 255 thresholds instead of a pow a sample.
  std::array<float, 255> thresholds;
  for (int i = 0; i < 255; ++i) thresholds[i] = srgbToLinear((float(i) + 0.5f) / 255.0f);
  std::vector<uint8_t> encoded(image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float value = std::clamp(image.pixels[i], 0.0f, 1.0f);
    encoded[i] =
        i % 4 == 3
            ? uint8_t(value * 255.0f + 0.5f)  // straight alpha
            : uint8_t(std::upper_bound(thresholds.begin(), thresholds.end(), value) - thresholds.begin());
  }
  auto file = image::encodePng(image.width, image.height, encoded);
  if (!file) return fileError(path, file.error().message);
  return image::writeAtomically(path, [&](const std::filesystem::path& temporary) -> Status {
    std::ofstream out(temporary, std::ios::binary);
    out.write(reinterpret_cast<const char*>(file->data()), std::streamsize(file->size()));
    out.close();
    if (!out) return fileError(path, "write failed");
    return {};
  });
}

}  // namespace prism
