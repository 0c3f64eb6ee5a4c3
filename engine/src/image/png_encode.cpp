#include "image/png_encode.hpp"

#include <zlib.h>

#include <array>
#include <string>

namespace prism::image {
namespace {

void appendBigEndian(std::vector<uint8_t>& out, uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(value >> shift));
}

// length, type, data, CRC of type and data
void appendChunk(std::vector<uint8_t>& out, const char (&type)[5], std::span<const uint8_t> data) {
  appendBigEndian(out, uint32_t(data.size()));
  const size_t typeAt = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + typeAt, uInt(out.size() - typeAt));
  appendBigEndian(out, uint32_t(crc));
}

}  // namespace

Result<std::vector<uint8_t>> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba) {
  const size_t stride = size_t(width) * 4;
  if (width == 0 || height == 0 || rgba.size() != stride * height) {
    return Error{"PNG: " + std::to_string(rgba.size()) + " bytes for a " + std::to_string(width) + "x" +
                 std::to_string(height) + " RGBA image"};
  }
  // Filter type 1 (Sub) on each row: each byte minus the same channel of the pixel left.
  std::vector<uint8_t> filtered((stride + 1) * height);
  for (uint32_t y = 0; y < height; ++y) {
    const uint8_t* row = rgba.data() + y * stride;
    uint8_t* to = filtered.data() + y * (stride + 1);
    to[0] = 1;
    for (size_t i = 0; i < stride; ++i) to[1 + i] = uint8_t(row[i] - (i >= 4 ? row[i - 4] : 0));
  }
  uLongf compressedSize = compressBound(uLong(filtered.size()));
  std::vector<uint8_t> compressed(compressedSize);
  if (compress2(compressed.data(), &compressedSize, filtered.data(), uLong(filtered.size()), 6) != Z_OK) {
    return Error{"PNG: zlib compression failed"};
  }
  compressed.resize(compressedSize);

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> header;
  appendBigEndian(header, width);
  appendBigEndian(header, height);
  header.insert(header.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, adaptive filters, no interlace
  appendChunk(png, "IHDR", header);
  appendChunk(png, "IDAT", compressed);
  appendChunk(png, "IEND", {});
  return png;
}

}  // namespace prism::image
