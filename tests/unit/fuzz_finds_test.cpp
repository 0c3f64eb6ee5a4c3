// What the fuzzer found in the loaders (tests/fuzz), one test each: the input stays in the
// corpus as regression_* (replayed under ctest and by the fuzz build) and must be a named
// error, or, where the file is legal, read right.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image_diff.hpp"
#include "prism/image.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

// Loads corpus input `target`/`name`: an error saying "<path>: <problem>...".
void expectRefused(const char* target, const char* name, const std::string& problem) {
  const fs::path path = fs::path(PRISM_FUZZ_CORPUS_DIR) / target / name;
  const auto refused = loadImage(path);
  ASSERT_FALSE(refused.ok()) << path;
  EXPECT_NE(refused.error().message.find(path.string() + ": " + problem), std::string::npos)
      << refused.error().message;
}

TEST(ImageIoFuzzFinds, AJpegWhoseHuffmanTableOverflowsIsANamedError) {
  // Debian's stb_image wrote past a Huffman table whose code counts sum past 256 (UBSan:
  // index 257 out of bounds).
  expectRefused("png", "regression_jpeg_huffman_overflow.jpg", "corrupt JPEG: a Huffman table claims");
}

TEST(ImageIoFuzzFinds, AFileThatRanTheLoaderOutOfMemoryIsRefused) {
  // prism_fuzz_exr reads any format loadImage detects: a JPEG of a few hundred bytes made
  // stb_image allocate past 2 GiB. Refused by the Huffman table screen.
  expectRefused("exr", "regression_out_of_memory.bin", "");
}

TEST(ImageIoFuzzFinds, AJpegScanUsingAnUndefinedHuffmanTableIsANamedError) {
  // A scan naming DC table 3 and AC table 2, which no DHT segment defines, made stb_image
  // decode with an uninitialised table and index far past its 256 values.
  expectRefused("png", "regression_jpeg_scan_uses_an_undefined_huffman_table.jpg",
                "corrupt JPEG: a scan uses DC Huffman table 3");
}

TEST(ImageIoFuzzFinds, AJpegWhoseFrameUsesAnUndefinedQuantizationTableIsANamedError) {
  // Issue 29's fuzz round: a JPEG with no DQT segment made stb_image dequantize with
  // uninitialised memory (UBSan: signed overflow in -64770 * 33279).
  expectRefused("png", "regression_jpeg_quantization_table_undefined.jpg",
                "corrupt JPEG: the frame uses quantization table 0, which no DQT segment defines");
}

TEST(ImageIoFuzzFinds, AnExrDataWindowFarOffTheOriginIsANamedErrorWithoutUndefinedBehaviour) {
  // Issue 29's fuzz round: a data window near -2^31 shifted the frame buffer's base
  // pointer outside any object (UBSan: pointer index overflow). The base is an address now.
  expectRefused("exr", "regression_data_window_far_off_the_origin.exr", "cannot read OpenEXR file");
}

TEST(ImageIoFuzzFinds, AnExrDataWindowWiderThanAnyImageIsRefusedBeforeOpenExrSizesItsBuffers) {
  // Issue 29's fuzz round: a window of about 2^27 x 1 passed the pixel count and OpenEXR
  // allocated a 2 GiB line buffer opening the file. Each side is capped too.
  expectRefused("exr", "regression_data_window_wider_than_any_image.exr",
                "corrupt OpenEXR header: a data window of");
}

TEST(ImageIoFuzzFinds, AJpegFrameLargerThanTheFileCanEncodeIsANamedError) {
  // Timeout: 653 bytes claiming 16400 x 2064, which stb_image decoded for seconds.
  expectRefused("png", "regression_jpeg_frame_larger_than_the_file.jpg",
                "truncated JPEG: 16400x2064 needs at least");
}

TEST(ImageIoFuzzFinds, APngChunkLongerThanTheFileIsANamedError) {
  // Out of memory: an IDAT chunk claiming ~2 GiB made stb_image allocate it for 162 bytes.
  expectRefused("png", "regression_png_chunk_longer_than_the_file.png", "corrupt PNG: chunk 'IDAT' claims");
}

TEST(ImageIoFuzzFinds, AnEmptyFirstPngDataChunkIsDroppedAndTheImageReadsTheSame) {
  // A zero-length IDAT chunk first made stb_image memcpy into a null buffer (UBSan; the
  // input is regression_png_empty_first_idat.png). Such chunks are legal and empty: they
  // are dropped, and a PNG with one reads as it does without.
  const fs::path dir = fs::path(test::testOutputDir()) / "fuzz_finds";
  fs::create_directories(dir);
  const fs::path plain = dir / "plain.png", padded = dir / "empty_idat.png";
  ImageRgba32f image = ImageRgba32f::filled(5, 3, 0.1f, 0.5f, 0.9f, 1.0f);
  image.at(2, 1)[0] = 1.0f;
  ASSERT_TRUE(writePng(plain, image).ok());
  std::ifstream in(plain, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // After the signature (8) and IHDR (25): a zero-length IDAT with its CRC.
  const char empty[12] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', char(0x35), char(0xAF), char(0x06), char(0x1E)};
  bytes.insert(bytes.begin() + 33, std::begin(empty), std::end(empty));
  std::ofstream(padded, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  const auto want = loadImage(plain), got = loadImage(padded);
  ASSERT_TRUE(want.ok() && got.ok()) << (got.ok() ? "" : got.error().message);
  EXPECT_EQ(got->pixels, want->pixels);
}

TEST(ImageIoFuzzFinds, ARadianceHdrClaimingMoreRowsThanItHoldsIsRefusedBeforeAllocating) {
  // Timeout: 65 bytes claiming 402 x 21222, which took seconds zeroing memory for it.
  expectRefused("hdr", "regression_claims_more_rows_than_it_holds.hdr",
                "truncated Radiance HDR: 402x21222 needs at least");
}

TEST(ImageIoFuzzFinds, AnExrAttributeLargerThanTheFileIsRefused) {
  // Timeout: a 143-byte EXR whose header claims an 825 MB string, which OpenEXR allocated.
  expectRefused("exr", "regression_attribute_larger_than_the_file.exr",
                "corrupt OpenEXR header: attribute 'tware' claims 825194081 bytes");
}

TEST(ImageIoFuzzFinds, ExrTypedAttributesAreWalkedAsOpenExrReadsThem) {
  // Timeout: a channel list whose size field says 73 bytes while OpenEXR reads it up to its
  // empty name, so OpenEXR went on into bytes that claimed a 2 GiB attribute.
  expectRefused("exr", "regression_typed_attributes_read_past_their_size.exr",
                "corrupt OpenEXR header: attribute");
}

TEST(ImageIoFuzzFinds, AnExrDataWindowPastTheLimitIsRefusedBeforeOpenExrSizesItsBuffers) {
  // Timeout: a data window 2,162,944 pixels wide, for which OpenEXR sized its line buffers
  // on open (before Prism's own size check).
  expectRefused("exr", "regression_data_window_too_wide.exr",
                "corrupt OpenEXR header: a data window of 2162944x257 (Prism reads up to 32768 a side");
}

}  // namespace
}  // namespace prism
