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
#include <string>

#include "image/atomic_write.hpp"
#include "image/exr_io.hpp"
#include "image/input_file.hpp"
#include "image/png_encode.hpp"
#include "image/radiance_hdr.hpp"
#include "image/stb_input_screen.hpp"
#include "prism/image.hpp"
#include "prism/try.hpp"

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

bool startsWith(const std::vector<stbi_uc>& bytes, std::initializer_list<stbi_uc> prefix) {
  return bytes.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), bytes.begin());
}

// Why a PNG or JPEG file is cut short, or empty: stb_image decodes what is there and
// fills the rest, so the end of the file is checked first.
std::string truncation(const std::vector<stbi_uc>& bytes, bool png) {
  if (png) {
    static constexpr stbi_uc kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    const bool ends = bytes.size() >= 8 + sizeof(kIend) &&
                      std::equal(std::begin(kIend), std::end(kIend), bytes.end() - sizeof(kIend));
    return ends ? "" : "truncated PNG: it does not end with an IEND chunk";
  }
  // The last start of scan (0xFFDA; entropy-coded data escapes 0xFF) needs an end of
  // image (0xFFD9) after it.
  const stbi_uc sos[2] = {0xFF, 0xDA}, eoi[2] = {0xFF, 0xD9};
  const auto scan = std::find_end(bytes.begin(), bytes.end(), std::begin(sos), std::end(sos));
  if (scan == bytes.end()) return "truncated JPEG: no image data";
  const bool ends = std::search(scan, bytes.end(), std::begin(eoi), std::end(eoi)) != bytes.end();
  return ends ? "" : "truncated JPEG: no end-of-image marker after the image data";
}

// Why a header's size is refused ("" if it is not), before anything is allocated for it.
std::string sizeProblem(const char* format, uint64_t width, uint64_t height) {
  if (width > 0 && height > 0 && width <= kMaxDimension && height <= kMaxDimension &&
      width * height <= image::kMaxImagePixels)
    return "";
  return std::string(format) + " header claims " + std::to_string(width) + "x" + std::to_string(height) +
         " pixels: Prism reads up to " + std::to_string(kMaxDimension) + " a side and " +
         std::to_string(image::kMaxImagePixels) + " pixels";
}

// The size in a PNG's IHDR chunk, which stb_image only reports as "unknown image type"
// when it is too large for it.
std::string pngSizeProblem(const std::vector<stbi_uc>& bytes) {
  if (bytes.size() < 24 || std::memcmp(&bytes[12], "IHDR", 4) != 0) return "corrupt PNG: no IHDR chunk first";
  const auto big32 = [&](size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 | uint32_t(bytes[at + 2]) << 8 |
           bytes[at + 3];
  };
  return sizeProblem("PNG", big32(16), big32(20));
}

// Decodes PNG or JPEG with stb_image: 16 or 8 bits (sRGB colour, linear alpha).
Result<ImageRgba32f> decodeWithStb(const std::filesystem::path& path, std::vector<stbi_uc> bytes) {
  const bool png = startsWith(bytes, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
  if (!png && !startsWith(bytes, {0xFF, 0xD8, 0xFF})) {
    return fileError(path, "not a readable image (Prism reads OpenEXR, Radiance HDR, PNG and JPEG)");
  }
  if (const std::string cut = truncation(bytes, png); !cut.empty()) return fileError(path, cut);
  if (const std::string corrupt = png ? image::screenPng(bytes) : image::unsafeJpegStructure(bytes);
      !corrupt.empty())
    return fileError(path, corrupt);
  if (const std::string problem = png ? pngSizeProblem(bytes) : ""; !problem.empty())
    return fileError(path, problem);
  const int length = int(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
    return fileError(path, std::string("not a readable image (") + stbi_failure_reason() + ")");
  }
  if (const std::string problem =
          sizeProblem(png ? "PNG" : "JPEG", uint64_t(std::max(width, 0)), uint64_t(std::max(height, 0)));
      !problem.empty())
    return fileError(path, problem);
  const bool sixteen = stbi_is_16_bit_from_memory(bytes.data(), length);
  void* decoded =
      sixteen
          ? static_cast<void*>(stbi_load_16_from_memory(bytes.data(), length, &width, &height, &channels, 0))
          : static_cast<void*>(stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 0));
  if (!decoded) return fileError(path, std::string("cannot decode pixels (") + stbi_failure_reason() + ")");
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
  if (const std::string problem = image::inputFileProblem(path); !problem.empty())
    return fileError(path, problem);
  if (image::isExrFile(path)) {
    PRISM_TRY_ASSIGN(image::ExrPixels exr, image::readExr(path, kMaxDimension));
    return ImageRgba32f{exr.width, exr.height, std::move(exr.rgba)};
  }
  PRISM_TRY_ASSIGN(std::vector<stbi_uc> bytes, readBytes(path));
  if (image::looksLikeRadianceHdr(bytes)) {
    auto decoded = image::decodeRadianceHdr(bytes, kMaxDimension);
    if (!decoded) return fileError(path, decoded.error().message);
    return decoded;
  }
  return decodeWithStb(path, std::move(bytes));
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
