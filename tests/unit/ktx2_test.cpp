// KTX 2.0 cube chains: exact round trip, and the file's structure checked by a parser
// written here from the spec, independent of the writer.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "image_diff.hpp"
#include "prism/image/ktx2.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

std::vector<CubeRgba32f> numberedChain(uint32_t size, uint32_t levels) {
  std::vector<CubeRgba32f> chain;
  for (uint32_t level = 0; level < levels; ++level) {
    CubeRgba32f cube;
    cube.size = std::max(1u, size >> level);
    for (uint32_t face = 0; face < 6; ++face) {
      cube.faces[face] = ImageRgba32f::filled(cube.size, cube.size, 0, 0, 0, 0);
      for (size_t i = 0; i < cube.faces[face].pixels.size(); ++i) {
        cube.faces[face].pixels[i] = float(level * 60 + face * 10 + i % 97) * 0.25f;  // exact in half
      }
    }
    chain.push_back(std::move(cube));
  }
  return chain;
}

struct Bytes {
  std::vector<uint8_t> data;
  uint32_t u32(size_t at) const {
    uint32_t v;
    std::memcpy(&v, &data.at(at + 3) - 3, 4);
    return v;
  }
  uint64_t u64(size_t at) const {
    uint64_t v;
    std::memcpy(&v, &data.at(at + 7) - 7, 8);
    return v;
  }
};

Bytes readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())};
}

class Ktx2 : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::testOutputDir()) / "ktx2";
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

TEST_F(Ktx2, RoundTripIsExact) {
  const auto chain = numberedChain(16, 5);
  const fs::path path = dir_ / "chain.ktx2";
  ASSERT_TRUE(writeKtx2Cube(path, chain).ok());
  const auto loaded = loadKtx2Cube(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->size(), chain.size());
  for (size_t level = 0; level < chain.size(); ++level) {
    for (int face = 0; face < 6; ++face) {
      EXPECT_EQ((*loaded)[level].faces[face].pixels, chain[level].faces[face].pixels) << level << " " << face;
    }
  }
}

TEST_F(Ktx2, StructureFollowsTheSpec) {
  constexpr uint32_t kSize = 16, kLevels = 5;
  const fs::path path = dir_ / "structure.ktx2";
  ASSERT_TRUE(writeKtx2Cube(path, numberedChain(kSize, kLevels)).ok());
  const Bytes file = readAll(path);
  const uint8_t identifier[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
  ASSERT_EQ(std::memcmp(file.data.data(), identifier, 12), 0);
  EXPECT_EQ(file.u32(12), 109u) << "vkFormat R32G32B32A32_SFLOAT";
  EXPECT_EQ(file.u32(16), 4u) << "typeSize";
  EXPECT_EQ(file.u32(20), kSize);
  EXPECT_EQ(file.u32(24), kSize);
  EXPECT_EQ(file.u32(28), 0u) << "pixelDepth";
  EXPECT_EQ(file.u32(32), 0u) << "layerCount (not an array)";
  EXPECT_EQ(file.u32(36), 6u) << "faceCount";
  EXPECT_EQ(file.u32(40), kLevels);
  EXPECT_EQ(file.u32(44), 0u) << "supercompressionScheme";
  const uint32_t dfdOffset = file.u32(48), dfdLength = file.u32(52), kvdOffset = file.u32(56),
                 kvdLength = file.u32(60);
  EXPECT_EQ(file.u64(64), 0u);
  EXPECT_EQ(file.u64(72), 0u);
  // Level index right after the header, then the DFD.
  EXPECT_EQ(dfdOffset, 80u + 24u * kLevels);
  EXPECT_EQ(file.u32(dfdOffset), dfdLength) << "dfdTotalSize";
  EXPECT_EQ(file.u32(dfdOffset + 8) & 0xFFFF, 2u) << "DFD version 2";
  EXPECT_EQ(file.data[dfdOffset + 12], 1u) << "colorModel RGBSDA";
  EXPECT_EQ(file.data[dfdOffset + 14], 1u) << "transfer linear";
  EXPECT_EQ(file.data[dfdOffset + 20], 16u) << "bytesPlane0";
  EXPECT_EQ((file.u32(dfdOffset + 8) >> 16) + 4, dfdLength);
  EXPECT_EQ(kvdOffset, dfdOffset + dfdLength);
  const std::string kvd(file.data.begin() + kvdOffset, file.data.begin() + kvdOffset + kvdLength);
  EXPECT_NE(kvd.find("KTXwriter"), std::string::npos);
  EXPECT_NE(kvd.find(std::string("KTXorientation\0rd", 17)), std::string::npos);
  // Levels: 16-byte aligned, exact sizes, smallest first, the last one ending the file.
  uint64_t previousOffset = file.data.size();
  for (uint32_t level = 0; level < kLevels; ++level) {
    const uint64_t offset = file.u64(80 + 24 * level), length = file.u64(88 + 24 * level);
    const uint64_t size = std::max(1u, kSize >> level);
    EXPECT_EQ(offset % 16, 0u) << level;
    EXPECT_EQ(length, size * size * 6 * 16) << level;
    EXPECT_EQ(file.u64(96 + 24 * level), length) << "uncompressedByteLength";
    EXPECT_LT(offset, previousOffset) << "level " << level << " must come before level " << level - 1;
    if (level == 0) {
      EXPECT_EQ(offset + length, file.data.size());
    }
    previousOffset = offset;
  }
  EXPECT_GE(file.u64(80 + 24 * (kLevels - 1)), kvdOffset + kvdLength);
}

TEST_F(Ktx2, BadFilesAreErrorsNamingThePath) {
  const fs::path whole = dir_ / "whole.ktx2";
  ASSERT_TRUE(writeKtx2Cube(whole, numberedChain(8, 4)).ok());
  const fs::path truncated = dir_ / "truncated.ktx2";
  fs::copy_file(whole, truncated, fs::copy_options::overwrite_existing);
  fs::resize_file(truncated, fs::file_size(whole) - 10);
  auto loaded = loadKtx2Cube(truncated);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(truncated.string()), std::string::npos) << loaded.error().message;
  EXPECT_NE(loaded.error().message.find("level 0"), std::string::npos) << loaded.error().message;

  const fs::path text = dir_ / "text.ktx2";
  std::ofstream(text) << "not a texture at all, but long enough to have a header......................";
  loaded = loadKtx2Cube(text);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("not a KTX 2.0 file"), std::string::npos) << loaded.error().message;

  std::vector<CubeRgba32f> wrong = numberedChain(8, 3);
  wrong[2] = numberedChain(8, 1)[0];
  const Status status = writeKtx2Cube(dir_ / "wrong.ktx2", wrong);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("level 2 is 8 wide, expected 2"), std::string::npos)
      << status.error().message;
  EXPECT_FALSE(fs::exists(dir_ / "wrong.ktx2"));
}

// Every shorter file is an error, and no corrupted header byte makes the reader crash or
// read past the file (the asan preset checks the latter).
TEST_F(Ktx2, EveryTruncationAndHeaderCorruptionIsHandled) {
  const fs::path whole = dir_ / "whole.ktx2";
  ASSERT_TRUE(writeKtx2Cube(whole, numberedChain(4, 3)).ok());
  const Bytes original = readAll(whole);
  const fs::path damaged = dir_ / "damaged.ktx2";
  const auto write = [&](const std::vector<uint8_t>& bytes, size_t length) {
    std::ofstream(damaged, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(length));
  };
  for (size_t length = 0; length < original.data.size(); ++length) {
    write(original.data, length);
    auto loaded = loadKtx2Cube(damaged);
    ASSERT_FALSE(loaded.ok()) << "a file cut to " << length << " bytes was accepted";
    ASSERT_NE(loaded.error().message.find(damaged.string()), std::string::npos) << loaded.error().message;
  }
  // The header and level index: identifier, format, sizes, counts, offsets.
  const size_t headerAndIndex = 80 + 3 * 24;
  int refused = 0;
  for (size_t at = 0; at < headerAndIndex; ++at) {
    for (const uint8_t value : {uint8_t(0x00), uint8_t(0x7F), uint8_t(0xFF)}) {
      std::vector<uint8_t> bytes = original.data;
      if (bytes[at] == value) continue;
      bytes[at] = value;
      write(bytes, bytes.size());
      refused += loadKtx2Cube(damaged).ok() ? 0 : 1;
    }
  }
  EXPECT_GT(refused, 100) << "most header corruptions must be refused";
}

}  // namespace
}  // namespace prism
