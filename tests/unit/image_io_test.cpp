#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <OpenImageIO/imageio.h>

#include "image_diff.hpp"
#include "prism/image.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::testOutputDir()) / "image_io" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

// Values across magnitudes, including ones float16 cannot hold exactly.
ImageRgba32f hdrRamp(uint32_t width, uint32_t height) {
  ImageRgba32f image = ImageRgba32f::filled(width, height, 0, 0, 0, 1);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = std::ldexp(1.0f + float(x) / 7.0f, int(y) - 8);
      p[1] = 1000.0f * float(x + 1) / float(y + 3);
      p[2] = 1e-3f * float(x * y);
      p[3] = float(x) / float(width);
    }
  }
  return image;
}

bool containsTemporaryFiles(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().string().find("prism-tmp") != std::string::npos) return true;
  }
  return false;
}

TEST_F(ImageIo, FloatExrRoundTripIsExact) {
  const ImageRgba32f original = hdrRamp(13, 17);
  const fs::path path = dir_ / "ramp.exr";
  ASSERT_TRUE(writeExr(path, original, ExrPixelType::Float).ok());
  const auto loaded = loadImage(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->width, 13u);
  EXPECT_EQ(loaded->height, 17u);
  EXPECT_EQ(loaded->pixels, original.pixels);  // bit for bit
}

TEST_F(ImageIo, HalfExrRoundsToHalfPrecision) {
  const ImageRgba32f original = hdrRamp(8, 8);
  const fs::path path = dir_ / "ramp_half.exr";
  ASSERT_TRUE(writeExr(path, original, ExrPixelType::Half).ok());
  const auto loaded = loadImage(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  for (size_t i = 0; i < original.pixels.size(); ++i) {
    const float expected = original.pixels[i];
    // float16 keeps 11 significant bits: relative error <= 2^-11 for normal values.
    EXPECT_NEAR(loaded->pixels[i], expected, std::abs(expected) * 4.9e-4f + 6.2e-5f) << i;
  }
}

TEST_F(ImageIo, PngRoundTripWithinOneStep) {
  ImageRgba32f original = ImageRgba32f::filled(16, 16, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 16; ++y) {
    for (uint32_t x = 0; x < 16; ++x) {
      float* p = original.at(x, y);
      p[0] = float(x) / 15.0f;
      p[1] = float(y) / 15.0f;
      p[2] = float(x * y) / 225.0f;
      p[3] = float(x + y) / 30.0f;
    }
  }
  const fs::path path = dir_ / "gradient.png";
  ASSERT_TRUE(writePng(path, original).ok());
  const auto loaded = loadImage(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  for (size_t i = 0; i < original.pixels.size(); ++i) {
    // PNG stores sRGB-encoded 8-bit values: compare in that encoding.
    const bool alpha = i % 4 == 3;
    const float want = alpha ? original.pixels[i] : linearToSrgb(original.pixels[i]);
    const float got = alpha ? loaded->pixels[i] : linearToSrgb(loaded->pixels[i]);
    EXPECT_NEAR(got, want, 1.0f / 255.0f) << "component " << i;
  }
}

// Prism's PNG writer checked by another decoder (OpenImageIO, through libpng, which
// verifies the chunk CRCs and the zlib stream): every 8-bit value, at an odd width.
TEST_F(ImageIo, PngDecodesExactlyWithLibpng) {
  constexpr uint32_t kWidth = 37, kHeight = 5;
  ImageRgba32f original = ImageRgba32f::filled(kWidth, kHeight, 0, 0, 0, 1);
  for (uint32_t i = 0; i < kWidth * kHeight * 4; ++i) original.pixels[i] = float((i * 37) % 256) / 255.0f;
  const fs::path path = dir_ / "odd.png";
  ASSERT_TRUE(writePng(path, original).ok());
  auto input = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(input) << OIIO::geterror();
  const OIIO::ImageSpec& spec = input->spec();
  ASSERT_EQ(spec.width, int(kWidth));
  ASSERT_EQ(spec.height, int(kHeight));
  ASSERT_EQ(spec.nchannels, 4);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha, as written
  input->close();
  input = OIIO::ImageInput::open(path.string(), &config);
  ASSERT_TRUE(input);
  std::vector<uint8_t> bytes(kWidth * kHeight * 4);
  ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, bytes.data())) << input->geterror();
  for (size_t i = 0; i < bytes.size(); ++i) {
    const bool alpha = i % 4 == 3;
    const float value = original.pixels[i];
    const int expected = int((alpha ? value : linearToSrgb(value)) * 255.0f + 0.5f);
    ASSERT_EQ(int(bytes[i]), expected) << "byte " << i;
  }
}

TEST_F(ImageIo, MissingFileNamesThePath) {
  const fs::path path = dir_ / "does_not_exist.exr";
  const auto loaded = loadImage(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(path.string()), std::string::npos) << loaded.error().message;
  EXPECT_NE(loaded.error().message.find("no such file"), std::string::npos);
}

TEST_F(ImageIo, TruncatedExrIsAnErrorNamingThePath) {
  const fs::path whole = dir_ / "whole.exr";
  ASSERT_TRUE(writeExr(whole, hdrRamp(64, 64), ExrPixelType::Float).ok());
  const auto size = fs::file_size(whole);
  for (const auto keep : {size / 2, size_t(40), size - 1}) {
    const fs::path truncated = dir_ / ("truncated_" + std::to_string(keep) + ".exr");
    fs::copy_file(whole, truncated);
    fs::resize_file(truncated, keep);
    const auto loaded = loadImage(truncated);
    ASSERT_FALSE(loaded.ok()) << "kept " << keep << " of " << size << " bytes";
    EXPECT_NE(loaded.error().message.find(truncated.string()), std::string::npos) << loaded.error().message;
  }
}

// Files written by another tool (OpenImageIO) in the formats Prism reads with stb_image.
void writeWithOiio(const fs::path& path, int width, int height, int channels, OIIO::TypeDesc format,
                   const std::vector<float>& pixels) {
  auto output = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(output) << path;
  OIIO::ImageSpec spec(width, height, channels, format);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(output->open(path.string(), spec)) << output->geterror();
  ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << output->geterror();
  ASSERT_TRUE(output->close());
}

TEST_F(ImageIo, ReadsRadianceHdrAs8BitMantissaLinear) {
  const fs::path path = dir_ / "sky.hdr";
  const std::vector<float> rgb = {0.5f, 2.0f, 100.0f, 1e-2f, 3.0f, 40000.0f};
  writeWithOiio(path, 2, 1, 3, OIIO::TypeDesc::FLOAT, rgb);
  const auto loaded = loadImage(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->width, 2u);
  for (int i = 0; i < 6; ++i) {
    // RGBE keeps 8 mantissa bits relative to the pixel's largest component.
    const float largest = i < 3 ? 100.0f : 40000.0f;
    EXPECT_NEAR(loaded->pixels[(i / 3) * 4 + i % 3], rgb[i], largest / 128.0f) << i;
  }
  EXPECT_EQ(loaded->pixels[3], 1.0f);
}

TEST_F(ImageIo, ReadsRunLengthRadianceHdrAndRefusesCorruptRuns) {
  const fs::path path = dir_ / "wide.hdr";  // 8 pixels and wider: run-length scanlines
  std::vector<float> rgb(40 * 3 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = i % 7 == 0 ? 5.0f : float(i % 11) * 0.3f + 0.01f;
  writeWithOiio(path, 40, 3, 3, OIIO::TypeDesc::FLOAT, rgb);
  const auto loaded = loadImage(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->width, 40u);
  ASSERT_EQ(loaded->height, 3u);
  for (size_t pixel = 0; pixel < 40 * 3; ++pixel) {
    const float largest = std::max({rgb[pixel * 3], rgb[pixel * 3 + 1], rgb[pixel * 3 + 2]});
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(loaded->pixels[pixel * 4 + c], rgb[pixel * 3 + c], largest / 128.0f) << pixel;
    }
  }

  // One 8-pixel scanline whose red channel starts with a run of 0 and one that runs past
  // the scanline's end (padded to the fewest bytes an 8-pixel scanline can take).
  for (const uint8_t badCount : {uint8_t(0), uint8_t(128 + 9)}) {
    const fs::path corrupt = dir_ / "corrupt.hdr";
    std::ofstream file(corrupt, std::ios::binary);
    file << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
    const uint8_t scanline[] = {2, 2, 0, 8, badCount, 1, 136, 1, 136, 1, 136, 1};
    file.write(reinterpret_cast<const char*>(scanline), sizeof(scanline));
    file.close();
    const auto refused = loadImage(corrupt);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(
        refused.error().message.find(corrupt.string() + ": corrupt Radiance HDR run in scanline 1 of 1"),
        std::string::npos)
        << refused.error().message;
  }
}

TEST_F(ImageIo, ReadsSixteenBitGreyAlphaPngAndJpegAsLinear) {
  const fs::path png = dir_ / "grey_alpha.png";
  writeWithOiio(png, 2, 1, 2, OIIO::TypeDesc::UINT16, {0.5f, 0.25f, 1.0f, 1.0f});
  const auto grey = loadImage(png);
  ASSERT_TRUE(grey.ok()) << grey.error().message;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(grey->pixels[c], srgbToLinear(0.5f), 1e-4f);
  EXPECT_NEAR(grey->pixels[3], 0.25f, 1e-4f);  // alpha stays linear
  EXPECT_NEAR(grey->pixels[4], 1.0f, 1e-4f);

  const fs::path jpeg = dir_ / "flat.jpg";
  writeWithOiio(jpeg, 16, 16, 3, OIIO::TypeDesc::UINT8, std::vector<float>(16 * 16 * 3, 0.5f));
  const auto flat = loadImage(jpeg);
  ASSERT_TRUE(flat.ok()) << flat.error().message;
  EXPECT_NEAR(flat->pixels[0], srgbToLinear(0.5f), 0.01f);
  EXPECT_EQ(flat->pixels[3], 1.0f);
}

// Progressive scans use only DC or only AC tables, defined between scans: the JPEG screen
// (stb_input_screen.cpp) must let a valid progressive file through.
TEST_F(ImageIo, ReadsProgressiveJpeg) {
  const fs::path path = dir_ / "progressive.jpg";
  std::vector<float> rgb(32 * 24 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = (i / 3) % 32 < 16 ? 0.2f : 0.8f;
  auto output = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(output);
  OIIO::ImageSpec spec(32, 24, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("jpeg:progressive", 1);
  ASSERT_TRUE(output->open(path.string(), spec)) << output->geterror();
  ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, rgb.data()));
  ASSERT_TRUE(output->close());
  const auto loaded = loadImage(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_NEAR(loaded->pixels[0], srgbToLinear(0.2f), 0.02f);
  EXPECT_NEAR(loaded->pixels[31 * 4], srgbToLinear(0.8f), 0.02f);
}

TEST_F(ImageIo, TruncatedPngIsAnErrorNamingThePath) {
  const fs::path whole = dir_ / "whole.png";
  ASSERT_TRUE(writePng(whole, hdrRamp(64, 64)).ok());
  const fs::path truncated = dir_ / "truncated.png";
  fs::copy_file(whole, truncated);
  fs::resize_file(truncated, fs::file_size(whole) / 2);
  const auto loaded = loadImage(truncated);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(truncated.string()), std::string::npos) << loaded.error().message;
}

// Cut anywhere (a sample of lengths for each format), a file is an error naming it.
TEST_F(ImageIo, EveryTruncationIsAnErrorNamingThePath) {
  std::vector<float> rgb(16 * 16 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = float(i % 37) * 0.5f + 0.1f;
  const fs::path hdr = dir_ / "cut_source.hdr", png = dir_ / "cut_source.png", exr = dir_ / "cut_source.exr",
                 jpeg = dir_ / "cut_source.jpg";
  writeWithOiio(hdr, 16, 16, 3, OIIO::TypeDesc::FLOAT, rgb);
  for (float& v : rgb) v = std::min(v / 20.0f, 1.0f);
  writeWithOiio(jpeg, 16, 16, 3, OIIO::TypeDesc::UINT8, rgb);
  ASSERT_TRUE(writePng(png, hdrRamp(16, 16)).ok());
  ASSERT_TRUE(writeExr(exr, hdrRamp(16, 16)).ok());
  for (const fs::path& whole : {hdr, png, exr, jpeg}) {
    ASSERT_TRUE(loadImage(whole).ok()) << whole;
    const auto size = fs::file_size(whole);
    const fs::path cut = dir_ / ("cut" + whole.extension().string());
    for (uintmax_t length = 0; length < size; length += std::max<uintmax_t>(1, size / 150)) {
      fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
      fs::resize_file(cut, length);
      const auto loaded = loadImage(cut);
      ASSERT_FALSE(loaded.ok()) << cut << " cut to " << length << " of " << size << " bytes was accepted";
      EXPECT_NE(loaded.error().message.find(cut.string()), std::string::npos) << loaded.error().message;
    }
  }
}

TEST_F(ImageIo, OtherFormatsAreRefusedNamingWhatIsRead) {
  const fs::path bmp = dir_ / "sky.bmp";
  writeWithOiio(bmp, 4, 4, 3, OIIO::TypeDesc::UINT8, std::vector<float>(4 * 4 * 3, 0.5f));
  const auto loaded = loadImage(bmp);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(
      loaded.error().message.find(bmp.string() + ": not a readable image (Prism reads OpenEXR, Radiance "
                                                 "HDR, PNG and JPEG)"),
      std::string::npos)
      << loaded.error().message;
}

TEST_F(ImageIo, TextFileNamedPngIsAnErrorNamingThePath) {
  const fs::path path = dir_ / "notes.png";
  std::ofstream(path) << "this is not a PNG file\n";
  const auto loaded = loadImage(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(path.string()), std::string::npos) << loaded.error().message;
}

TEST_F(ImageIo, FailedWriteLeavesNoFile) {
  // The destination is a directory: the rename fails after the temporary was written.
  const fs::path occupied = dir_ / "occupied.exr";
  fs::create_directories(occupied / "child");
  const Status status = writeExr(occupied, hdrRamp(4, 4));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find(occupied.string()), std::string::npos);
  EXPECT_FALSE(containsTemporaryFiles(dir_));

  const fs::path missingDir = dir_ / "no_such_dir" / "out.png";
  const Status png = writePng(missingDir, hdrRamp(4, 4));
  ASSERT_FALSE(png.ok());
  EXPECT_NE(png.error().message.find(missingDir.string()), std::string::npos) << png.error().message;
  EXPECT_FALSE(fs::exists(missingDir));
}

// A symlink planted where a predictable temporary name would be is never followed: the
// temporary is made exclusively under a fresh name, and the written file is an ordinary
// file with the usual permissions.
TEST_F(ImageIo, WritesNeverFollowASymlinkBesideTheDestination) {
  const fs::path victim = dir_ / "victim.txt";
  {
    std::ofstream out(victim);
    out << "keep me";
  }
  const fs::path destination = dir_ / "x.png";
  for (const char* planted : {"x.png.prism-tmp", ".x.png.prism-tmp"})
    fs::create_symlink(victim, dir_ / planted);
  ASSERT_TRUE(writePng(destination, hdrRamp(4, 4)).ok());
  std::ifstream in(victim);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "keep me");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(destination)));
  const fs::perms perms = fs::status(destination).permissions();
  EXPECT_NE(perms & fs::perms::owner_read, fs::perms::none);
  EXPECT_NE(perms & fs::perms::others_read, fs::perms::none)
      << "0644 under the usual umask, not mkstemp's 0600";
  size_t temporaries = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    if (entry.path().filename().string().find("prism-tmp-") != std::string::npos) ++temporaries;
  }
  EXPECT_EQ(temporaries, 0u) << "the fresh temporary was renamed away";
}

TEST_F(ImageIo, RejectsInconsistentImages) {
  ImageRgba32f broken{4, 4, std::vector<float>(10)};
  const Status status = writeExr(dir_ / "broken.exr", broken);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("needs 64"), std::string::npos) << status.error().message;
  EXPECT_FALSE(fs::exists(dir_ / "broken.exr"));
}

TEST(Srgb, TransferFunctionRoundTrips) {
  for (int i = 0; i <= 255; ++i) {
    const float encoded = float(i) / 255.0f;
    EXPECT_NEAR(linearToSrgb(srgbToLinear(encoded)), encoded, 1e-6f);
  }
  EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-5f);  // IEC 61966-2-1 reference value
}

}  // namespace
}  // namespace prism
