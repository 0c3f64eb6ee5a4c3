#include "image/screened_decode.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cstring>
#include <iterator>

#include "image/image_limits.hpp"
#include "image/stb_input_screen.hpp"

namespace prism::image {
namespace {

bool startsWith(const std::vector<uint8_t>& bytes, std::initializer_list<uint8_t> prefix) {
  return bytes.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), bytes.begin());
}

// Why a PNG or JPEG file is cut short, or empty: stb_image decodes what is there and
// fills the rest, so the end of the file is checked first.
std::string truncation(const std::vector<uint8_t>& bytes, bool png) {
  if (png) {
    static constexpr uint8_t kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    const bool ends = bytes.size() >= 8 + sizeof(kIend) &&
                      std::equal(std::begin(kIend), std::end(kIend), bytes.end() - sizeof(kIend));
    return ends ? "" : "truncated PNG: it does not end with an IEND chunk";
  }
  // The last start of scan (0xFFDA; entropy-coded data escapes 0xFF) needs an end of
  // image (0xFFD9) after it.
  const uint8_t sos[2] = {0xFF, 0xDA}, eoi[2] = {0xFF, 0xD9};
  const auto scan = std::find_end(bytes.begin(), bytes.end(), std::begin(sos), std::end(sos));
  if (scan == bytes.end()) return "truncated JPEG: no image data";
  const bool ends = std::search(scan, bytes.end(), std::begin(eoi), std::end(eoi)) != bytes.end();
  return ends ? "" : "truncated JPEG: no end-of-image marker after the image data";
}

// Why a header's size is refused ("" if it is not), before anything is allocated for it.
std::string sizeProblem(const char* format, uint64_t width, uint64_t height) {
  if (width > 0 && height > 0 && width <= kMaxDimension && height <= kMaxDimension &&
      width * height <= kMaxImagePixels)
    return "";
  return std::string(format) + " header claims " + std::to_string(width) + "x" + std::to_string(height) +
         " pixels: Prism reads up to " + std::to_string(kMaxDimension) + " a side and " +
         std::to_string(kMaxImagePixels) + " pixels";
}

// The size in a PNG's IHDR chunk, which stb_image only reports as "unknown image type"
// when it is too large for it.
std::string pngSizeProblem(const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 24 || std::memcmp(&bytes[12], "IHDR", 4) != 0) return "corrupt PNG: no IHDR chunk first";
  const auto big32 = [&](size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 | uint32_t(bytes[at + 2]) << 8 |
           bytes[at + 3];
  };
  return sizeProblem("PNG", big32(16), big32(20));
}

}  // namespace

Result<StbPixels> decodePngOrJpeg(std::vector<uint8_t> bytes, uint64_t* pixelBudget) {
  const bool png = startsWith(bytes, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
  if (!png && !startsWith(bytes, {0xFF, 0xD8, 0xFF}))
    return Error{"not a readable image (Prism reads OpenEXR, Radiance HDR, PNG and JPEG)"};
  if (const std::string cut = truncation(bytes, png); !cut.empty()) return Error{cut};
  if (const std::string corrupt = png ? screenPng(bytes) : unsafeJpegStructure(bytes); !corrupt.empty())
    return Error{corrupt};
  if (const std::string problem = png ? pngSizeProblem(bytes) : ""; !problem.empty()) return Error{problem};
  const int length = int(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  StbPixels pixels;
  if (!stbi_info_from_memory(bytes.data(), length, &pixels.width, &pixels.height, &pixels.channels))
    return Error{std::string("not a readable image (") + stbi_failure_reason() + ")"};
  const uint64_t width = uint64_t(std::max(pixels.width, 0)), height = uint64_t(std::max(pixels.height, 0));
  if (const std::string problem = sizeProblem(png ? "PNG" : "JPEG", width, height); !problem.empty())
    return Error{problem};
  if (pixelBudget) {
    if (width * height > *pixelBudget) {
      return Error{std::to_string(width) + "x" + std::to_string(height) + " pixels: past what is left (" +
                   std::to_string(*pixelBudget) + ") of the " + std::to_string(kMaxImagePixels) +
                   " pixels Prism decodes for one file's images"};
    }
    *pixelBudget -= width * height;
  }
  const bool sixteen = stbi_is_16_bit_from_memory(bytes.data(), length);
  int w = 0, h = 0, channels = 0;
  void* decoded =
      sixteen ? static_cast<void*>(stbi_load_16_from_memory(bytes.data(), length, &w, &h, &channels, 0))
              : static_cast<void*>(stbi_load_from_memory(bytes.data(), length, &w, &h, &channels, 0));
  if (!decoded) return Error{std::string("cannot decode pixels (") + stbi_failure_reason() + ")"};
  pixels.bits = sixteen ? 16 : 8;
  pixels.width = w, pixels.height = h, pixels.channels = channels;
  const size_t size = size_t(w) * h * channels * (sixteen ? 2 : 1);
  pixels.bytes.assign(static_cast<const uint8_t*>(decoded), static_cast<const uint8_t*>(decoded) + size);
  stbi_image_free(decoded);
  return pixels;
}

}  // namespace prism::image
