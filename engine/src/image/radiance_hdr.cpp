#include "image/radiance_hdr.hpp"

#include "image/image_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace prism::image {
namespace {

constexpr size_t kMaxHeaderLine = 4096;

struct Reader {
  std::span<const uint8_t> bytes;
  size_t at = 0;

  size_t left() const { return bytes.size() - at; }
  // The next header line without its line break (and a '\r' before it); false when the
  // data ends first or the line is absurdly long.
  bool line(std::string& out) {
    out.clear();
    while (at < bytes.size() && out.size() < kMaxHeaderLine) {
      const char c = char(bytes[at++]);
      if (c == '\n') {
        if (!out.empty() && out.back() == '\r') out.pop_back();
        return true;
      }
      out += c;
    }
    return false;
  }
};

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// RGBE: a shared exponent for three 8-bit mantissas (Greg Ward's rgbe.c convention).
void rgbeToLinear(const uint8_t* rgbe, float* rgba) {
  const float scale = rgbe[3] == 0 ? 0.0f : std::ldexp(1.0f, int(rgbe[3]) - 136);
  for (int c = 0; c < 3; ++c) rgba[c] = float(rgbe[c]) * scale;
  rgba[3] = 1.0f;
}

enum class Decoded { Ok, Truncated, Corrupt };

// One channel of a new-style run-length scanline into every 4th byte of `scanline`:
// a count byte above 128 repeats the next byte (count - 128) times, else `count` bytes
// follow as they are.
Decoded decodeRunLengthChannel(Reader& in, uint8_t* scanline, uint32_t width) {
  uint32_t x = 0;
  while (x < width) {
    if (in.left() == 0) return Decoded::Truncated;
    uint32_t count = in.bytes[in.at++];
    const bool run = count > 128;
    if (run) count -= 128;
    if (count == 0 || count > width - x) return Decoded::Corrupt;  // a run of nothing, or past the end
    if (in.left() < (run ? 1 : count)) return Decoded::Truncated;
    for (uint32_t i = 0; i < count; ++i, ++x) scanline[x * 4] = run ? in.bytes[in.at] : in.bytes[in.at + i];
    in.at += run ? 1 : count;
  }
  return Decoded::Ok;
}

}  // namespace

bool looksLikeRadianceHdr(std::span<const uint8_t> bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                              std::min<size_t>(bytes.size(), 16));
  return startsWith(text, "#?RADIANCE") || startsWith(text, "#?RGBE");
}

Result<ImageRgba32f> decodeRadianceHdr(std::span<const uint8_t> bytes, uint32_t maxDimension) {
  Reader in{bytes};
  std::string line;
  if (!in.line(line) || !looksLikeRadianceHdr(bytes)) return Error{"not a Radiance HDR file"};
  for (;;) {  // header variables up to an empty line
    if (!in.line(line)) return Error{"truncated Radiance HDR: the header does not end"};
    if (line.empty()) break;
    if (startsWith(line, "FORMAT=") && line != "FORMAT=32-bit_rle_rgbe") {
      return Error{"unsupported Radiance HDR " + line + " (only 32-bit_rle_rgbe)"};
    }
  }
  if (!in.line(line)) return Error{"truncated Radiance HDR: no image size line"};
  char yAxis[3] = {}, xAxis[3] = {};
  unsigned height = 0, width = 0;
  char extra = 0;
  if (std::sscanf(line.c_str(), "%2s %u %2s %u %c", yAxis, &height, xAxis, &width, &extra) != 4 ||
      std::strcmp(yAxis, "-Y") != 0 || std::strcmp(xAxis, "+X") != 0) {
    return Error{"unsupported Radiance HDR orientation '" + line + "' (only '-Y height +X width')"};
  }
  if (width == 0 || height == 0 || width > maxDimension || height > maxDimension ||
      uint64_t(width) * height > kMaxImagePixels) {
    return Error{"unsupported size " + std::to_string(width) + "x" + std::to_string(height)};
  }

  // New-style run length is marked per scanline by (2, 2, width); a first scanline
  // without the mark means the whole image is flat RGBE.
  const auto marked = [&] {
    return in.left() >= 4 && in.bytes[in.at] == 2 && in.bytes[in.at + 1] == 2 &&
           ((uint32_t(in.bytes[in.at + 2]) << 8) | in.bytes[in.at + 3]) == width;
  };
  const bool runLength = width >= 8 && width < 32768 && marked();
  // The fewest bytes the claimed size can take (a run codes at most 127 texels in 2 bytes),
  // checked before anything is allocated for it.
  const uint64_t leastBytes =
      runLength ? uint64_t(height) * (4 + 4 * 2 * ((width + 126) / 127)) : uint64_t(height) * width * 4;
  if (in.left() < leastBytes) {
    return Error{"truncated Radiance HDR: " + std::to_string(width) + "x" + std::to_string(height) +
                 " needs at least " + std::to_string(leastBytes) + " bytes of pixels, the file has " +
                 std::to_string(in.left())};
  }
  ImageRgba32f image{width, height, std::vector<float>(size_t(width) * height * 4)};
  std::vector<uint8_t> scanline(size_t(width) * 4);
  const auto scanlineError = [&](uint32_t y, const char* what) {
    return Error{std::string(what) + " in scanline " + std::to_string(y + 1) + " of " +
                 std::to_string(height)};
  };
  for (uint32_t y = 0; y < height; ++y) {
    if (runLength) {
      if (!marked()) {
        return in.left() < 4 ? scanlineError(y, "truncated Radiance HDR: data ends")
                             : scanlineError(y, "corrupt Radiance HDR: no run-length mark");
      }
      in.at += 4;
      for (int channel = 0; channel < 4; ++channel) {
        const Decoded decoded = decodeRunLengthChannel(in, scanline.data() + channel, width);
        if (decoded == Decoded::Truncated) return scanlineError(y, "truncated Radiance HDR: data ends");
        if (decoded == Decoded::Corrupt) return scanlineError(y, "corrupt Radiance HDR run");
      }
    } else {
      if (in.left() < scanline.size()) return scanlineError(y, "truncated Radiance HDR: data ends");
      std::memcpy(scanline.data(), in.bytes.data() + in.at, scanline.size());
      in.at += scanline.size();
    }
    float* row = &image.pixels[size_t(y) * width * 4];
    for (uint32_t x = 0; x < width; ++x) rgbeToLinear(&scanline[size_t(x) * 4], row + size_t(x) * 4);
  }
  return image;
}

}  // namespace prism::image
