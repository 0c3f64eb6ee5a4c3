#include "prism/image/ktx2.hpp"

#include <glm/gtc/packing.hpp>

#include <array>
#include <cstring>
#include <fstream>
#include <string>

#include "image/atomic_write.hpp"
#include "image/input_file.hpp"
#include "math/mip_levels.hpp"
#include "prism/image/radiance_policy.hpp"
#include "prism/try.hpp"

namespace prism {
namespace {

constexpr std::array<uint8_t, 12> kIdentifier = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                                 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr uint32_t kVkFormatRgba16f = 97;   // VK_FORMAT_R16G16B16A16_SFLOAT: read only
constexpr uint32_t kVkFormatRgba32f = 109;  // VK_FORMAT_R32G32B32A32_SFLOAT: written
constexpr uint32_t kTexelBytes = 16;        // written texels
constexpr size_t kHeaderBytes = 12 + 9 * 4 + 4 * 4 + 2 * 8;  // identifier, header, index
constexpr uint32_t kMaxSize = 16384;

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error{path.string() + ": " + problem};
}

void put32(std::vector<uint8_t>& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(value >> (8 * i)));
}
void put64(std::vector<uint8_t>& out, uint64_t value) {
  for (int i = 0; i < 8; ++i) out.push_back(uint8_t(value >> (8 * i)));
}
void set64(std::vector<uint8_t>& out, size_t at, uint64_t value) {
  for (int i = 0; i < 8; ++i) out[at + i] = uint8_t(value >> (8 * i));
}
void set32(std::vector<uint8_t>& out, size_t at, uint32_t value) {
  for (int i = 0; i < 4; ++i) out[at + i] = uint8_t(value >> (8 * i));
}
uint32_t get32(const std::vector<uint8_t>& in, size_t at) {
  uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value |= uint32_t(in[at + i]) << (8 * i);
  return value;
}
uint64_t get64(const std::vector<uint8_t>& in, size_t at) {
  uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value |= uint64_t(in[at + i]) << (8 * i);
  return value;
}
void pad(std::vector<uint8_t>& out, size_t alignment) {
  while (out.size() % alignment != 0) out.push_back(0);
}

// The basic data format descriptor of RGBA32F: RGBSDA, BT.709, linear, 4 float samples.
std::vector<uint8_t> formatDescriptor() {
  std::vector<uint8_t> block;
  constexpr uint32_t kBlockSize = 24 + 4 * 16;
  put32(block, 4 + kBlockSize);               // dfdTotalSize
  put32(block, 0);                            // vendorId 0, descriptorType 0
  put32(block, 2u | (kBlockSize << 16));      // versionNumber 2, descriptorBlockSize
  put32(block, 1u | (1u << 8) | (1u << 16));  // colorModel RGBSDA, primaries BT709, transfer linear, flags 0
  put32(block, 0);                            // texelBlockDimension 0..3 (1x1x1x1)
  put32(block, kTexelBytes);                  // bytesPlane0 = 16
  put32(block, 0);                            // bytesPlane4..7
  const uint8_t channels[4] = {0, 1, 2, 15};  // R, G, B, A
  for (int i = 0; i < 4; ++i) {
    const uint32_t channelType = channels[i] | 0x80u | 0x40u;            // float, signed
    put32(block, uint32_t(32 * i) | (31u << 16) | (channelType << 24));  // bitOffset, bitLength - 1, channel
    put32(block, 0);                                                     // samplePosition 0..3
    put32(block, 0xBF800000u);                                           // sampleLower: -1.0f
    put32(block, 0x3F800000u);                                           // sampleUpper: 1.0f
  }
  return block;
}

void putKeyValue(std::vector<uint8_t>& out, const std::string& key, const std::string& value) {
  put32(out, uint32_t(key.size() + 1 + value.size() + 1));
  out.insert(out.end(), key.begin(), key.end());
  out.push_back(0);
  out.insert(out.end(), value.begin(), value.end());
  out.push_back(0);
  pad(out, 4);
}

}  // namespace

Status writeKtx2Cube(const std::filesystem::path& path, const std::vector<CubeRgba32f>& levels) {
  if (levels.empty()) return fileError(path, "no levels to write");
  const uint32_t size = levels[0].size;
  if (size == 0 || size > kMaxSize)
    return fileError(path, "cube size " + std::to_string(size) + " out of range");
  for (size_t level = 0; level < levels.size(); ++level) {
    const uint32_t expected = std::max(1u, size >> level);
    if (levels[level].size != expected) {
      return fileError(path, "level " + std::to_string(level) + " is " + std::to_string(levels[level].size) +
                                 " wide, expected " + std::to_string(expected));
    }
    for (int face = 0; face < 6; ++face) {
      const std::vector<float>& pixels = levels[level].faces[face].pixels;
      if (pixels.size() != size_t(expected) * expected * 4) {
        return fileError(
            path, "level " + std::to_string(level) + " face " + std::to_string(face) + " has the wrong size");
      }
      if (const size_t bad = countNonFinite(pixels.data(), pixels.size()); bad > 0) {
        return fileError(path, "level " + std::to_string(level) + " face " + std::to_string(face) + " holds " +
                                   std::to_string(bad) + " NaN or infinite values: not written");
      }
    }
  }
  const auto levelCount = uint32_t(levels.size());
  std::vector<uint8_t> file(kIdentifier.begin(), kIdentifier.end());
  for (uint32_t value : {kVkFormatRgba32f, 4u /*typeSize*/, size, size, 0u, 0u, 6u, levelCount, 0u})
    put32(file, value);
  const size_t indexAt = file.size();
  for (int i = 0; i < 4; ++i) put32(file, 0);  // dfd, kvd offsets/lengths: set below
  put64(file, 0);                              // sgd
  put64(file, 0);
  const size_t levelIndexAt = file.size();
  for (uint32_t i = 0; i < levelCount * 3; ++i) put64(file, 0);

  const std::vector<uint8_t> dfd = formatDescriptor();
  set32(file, indexAt, uint32_t(file.size()));
  set32(file, indexAt + 4, uint32_t(dfd.size()));
  file.insert(file.end(), dfd.begin(), dfd.end());
  const size_t kvdAt = file.size();
  putKeyValue(file, "KTXorientation", "rd");
  putKeyValue(file, "KTXwriter", "Prism 0.1");
  set32(file, indexAt + 8, uint32_t(kvdAt));
  set32(file, indexAt + 12, uint32_t(file.size() - kvdAt));

  // Levels, smallest first, each aligned to lcm(texel size, 4) = 16.
  for (uint32_t level = levelCount; level-- > 0;) {
    pad(file, kTexelBytes);
    const size_t at = file.size();
    for (int face = 0; face < 6; ++face) {
      for (float value : levels[level].faces[face].pixels) {
        uint32_t bits;
        std::memcpy(&bits, &value, sizeof(bits));
        put32(file, bits);
      }
    }
    const uint64_t length = file.size() - at;
    set64(file, levelIndexAt + 24 * level, at);
    set64(file, levelIndexAt + 24 * level + 8, length);
    set64(file, levelIndexAt + 24 * level + 16, length);
  }
  return image::writeAtomically(path, [&](const std::filesystem::path& temporary) -> Status {
    std::ofstream out(temporary, std::ios::binary);
    out.write(reinterpret_cast<const char*>(file.data()), std::streamsize(file.size()));
    out.close();
    if (!out) return fileError(path, "write failed");
    return {};
  });
}

Result<std::vector<CubeRgba32f>> loadKtx2Cube(const std::filesystem::path& path) {
  PRISM_TRY_ASSIGN(const std::vector<uint8_t> file, image::readInputFile(path));
  if (file.size() < kHeaderBytes || std::memcmp(file.data(), kIdentifier.data(), kIdentifier.size()) != 0) {
    return fileError(path, "not a KTX 2.0 file");
  }
  const uint32_t vkFormat = get32(file, 12), width = get32(file, 20), height = get32(file, 24);
  const uint32_t faceCount = get32(file, 36), levelCount = get32(file, 40),
                 supercompression = get32(file, 44);
  if (vkFormat != kVkFormatRgba32f && vkFormat != kVkFormatRgba16f)
    return fileError(path, "vkFormat " + std::to_string(vkFormat) + " is neither RGBA32F nor RGBA16F");
  const uint32_t texelBytes = vkFormat == kVkFormatRgba32f ? 16 : 8;
  if (faceCount != 6 || width != height || width == 0 || width > kMaxSize || get32(file, 28) != 0 ||
      get32(file, 32) > 1) {
    return fileError(path,
                     "not a " + std::string(faceCount != 6 ? "cube map" : "square 2D cube") + " texture");
  }
  if (supercompression != 0) return fileError(path, "supercompressed files are not supported");
  const uint32_t fullChain = math::fullMipCount(width);
  if (levelCount == 0 || levelCount > fullChain)
    return fileError(path, "levelCount " + std::to_string(levelCount) + " out of range");
  const size_t levelIndexAt = kHeaderBytes;
  if (file.size() < levelIndexAt + size_t(levelCount) * 24) return fileError(path, "truncated level index");

  std::vector<CubeRgba32f> levels(levelCount);
  for (uint32_t level = 0; level < levelCount; ++level) {
    const uint64_t offset = get64(file, levelIndexAt + 24 * level);
    const uint64_t length = get64(file, levelIndexAt + 24 * level + 8);
    const uint32_t size = std::max(1u, width >> level);
    const uint64_t expected = uint64_t(size) * size * 6 * texelBytes;
    if (length != expected || offset > file.size() || length > file.size() - offset) {
      return fileError(path, "level " + std::to_string(level) + " (" + std::to_string(length) + " bytes at " +
                                 std::to_string(offset) + ") does not fit: file has " +
                                 std::to_string(file.size()) + " bytes, level needs " +
                                 std::to_string(expected));
    }
    CubeRgba32f& cube = levels[level];
    cube.size = size;
    size_t at = offset;
    for (int face = 0; face < 6; ++face) {
      cube.faces[face] = ImageRgba32f::filled(size, size, 0, 0, 0, 0);
      for (float& value : cube.faces[face].pixels) {
        if (texelBytes == 16) {
          const uint32_t bits = get32(file, at);
          std::memcpy(&value, &bits, sizeof(value));
        } else {
          value = glm::unpackHalf1x16(uint16_t(file[at] | (file[at + 1] << 8)));
        }
        at += texelBytes / 4;  // the bytes of one channel
      }
    }
  }
  return levels;
}

}  // namespace prism
