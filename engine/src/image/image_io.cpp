// Image files as linear float RGBA: OpenEXR through OpenEXR, PNG, JPEG, Radiance HDR,
// TGA and BMP in through stb_image, PNG out through zlib (png_encode). (Not OpenImageIO:
// Debian's build links ~260 libraries whose symbol binding adds ~0.2 s to the start of
// every process that links it, a host engine's included.)
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "image/atomic_write.hpp"
#include "image/exr_io.hpp"
#include "image/png_encode.hpp"
#include "prism/image.hpp"
#include "try.hpp"

namespace prism {
namespace {

constexpr uint32_t kMaxDimension = 32768;  // anything larger is a corrupt header, not an image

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

Result<std::vector<stbi_uc>> readBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return fileError(path, "cannot open for reading");
  std::vector<stbi_uc> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return fileError(path, "read failed");
  if (bytes.empty()) return fileError(path, "empty file");
  return bytes;
}

// Decodes with stb_image: float for Radiance HDR (linear), 16 or 8 bits otherwise (sRGB
// colour, linear alpha).
Result<ImageRgba32f> decodeWithStb(const std::filesystem::path& path, const std::vector<stbi_uc>& bytes) {
  const int length = int(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
    return fileError(path, std::string("not a readable image (") + stbi_failure_reason() + ")");
  }
  if (width <= 0 || height <= 0 || uint32_t(width) > kMaxDimension || uint32_t(height) > kMaxDimension) {
    return fileError(path, "unsupported size " + std::to_string(width) + "x" + std::to_string(height));
  }
  const bool hdr = stbi_is_hdr_from_memory(bytes.data(), length);
  const bool sixteen = stbi_is_16_bit_from_memory(bytes.data(), length);
  void* decoded =
      hdr ? static_cast<void*>(stbi_loadf_from_memory(bytes.data(), length, &width, &height, &channels, 0))
      : sixteen
          ? static_cast<void*>(stbi_load_16_from_memory(bytes.data(), length, &width, &height, &channels, 0))
          : static_cast<void*>(stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 0));
  if (!decoded) return fileError(path, std::string("cannot decode pixels (") + stbi_failure_reason() + ")");
  auto stored = [&](size_t index) -> float {
    if (hdr) return static_cast<const float*>(decoded)[index];
    if (sixteen) return static_cast<const stbi_us*>(decoded)[index] / 65535.0f;
    return static_cast<const stbi_uc*>(decoded)[index] / 255.0f;
  };
  auto colour = [&](size_t index) { return hdr ? stored(index) : srgbToLinear(stored(index)); };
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
  stbi_image_free(decoded);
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

Result<ImageRgba32f> loadImage(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return fileError(path, "no such file");
  if (image::isExrFile(path)) {
    PRISM_TRY_ASSIGN(image::ExrPixels exr, image::readExr(path, kMaxDimension));
    return ImageRgba32f{exr.width, exr.height, std::move(exr.rgba)};
  }
  PRISM_TRY_ASSIGN(const std::vector<stbi_uc> bytes, readBytes(path));
  return decodeWithStb(path, bytes);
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
