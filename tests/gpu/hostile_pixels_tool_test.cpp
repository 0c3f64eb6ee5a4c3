// Hostile pixels and suns past half-float through the tools, as a user meets them: an
// equirect EXR with one bad texel (NaN, +Inf, -Inf, negative) or a sun of 1e5-1e9, baked
// by prism-bake and rendered by prism-render. The policy (README, "Hostile pixels"):
// negatives are clamped to 0 with a count, NaN/Inf are a named error unless
// --non-finite zero; no output ever holds NaN or Inf, sh9.json stays JSON.
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "bake_outputs.hpp"
#include "image_diff.hpp"
#include "prism/image.hpp"
#include "prism/image/ktx2.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;
constexpr uint32_t kWidth = 256, kHeight = 128;

fs::path outputDir(const std::string& name) {
  return test::freshOutputDir(fs::path("hostile_pixels") / name);
}

// A smooth sky (brighter up), with `texel` at (x, y) set to `value` in every channel.
ImageRgba32f sky(float value, uint32_t x = 100, uint32_t y = 40) {
  ImageRgba32f image = ImageRgba32f::filled(kWidth, kHeight, 0, 0, 0, 1);
  for (uint32_t row = 0; row < kHeight; ++row) {
    for (uint32_t column = 0; column < kWidth; ++column) {
      const float up = 1.0f - float(row) / kHeight;
      float* p = image.at(column, row);
      p[0] = 0.4f + 0.6f * up;
      p[1] = 0.5f + 0.5f * up;
      p[2] = 0.7f + 0.3f * up;
    }
  }
  float* bad = image.at(x, y);
  bad[0] = bad[1] = bad[2] = value;
  return image;
}

// Written with OpenEXR itself: Prism's writers refuse NaN and infinity.
fs::path writeSky(const fs::path& dir, const ImageRgba32f& image) {
  const fs::path path = dir / "sky.exr";
  bool finite = true;
  for (const float value : image.pixels) finite = finite && std::isfinite(value);
  if (finite) {
    EXPECT_TRUE(writeExr(path, image, ExrPixelType::Float).ok());
    return path;
  }
  std::vector<Imf::Rgba> pixels(size_t(image.width) * image.height);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const float* p = &image.pixels[i * 4];
    pixels[i] = Imf::Rgba(p[0], p[1], p[2], p[3]);  // half is fine: these skies have no sun
  }
  Imf::RgbaOutputFile file(path.c_str(), int(image.width), int(image.height), Imf::WRITE_RGBA);
  file.setFrameBuffer(pixels.data(), 1, image.width);
  file.writePixels(int(image.height));
  return path;
}

constexpr const char* kBakeSettings = " --size 32 --irradiance-size 8 --samples 32 --validation";
constexpr const char* kRenderSettings =
    " --scene default --size 64x36 --cube-size 32 --tonemap none --validation";

TEST(HostilePixelsTool, NanAndInfinityAreANamedErrorAndNothingIsWritten) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (const float bad : {nan, inf, -inf}) {
    const fs::path dir = outputDir("non_finite");
    const fs::path source = writeSky(dir, sky(bad, 17, 9));
    const fs::path out = dir / "bake";
    test::ToolRun run =
        test::runTool(PRISM_BAKE_PATH, "--env " + source.string() + kBakeSettings + " --out " + out.string());
    EXPECT_NE(run.exitCode, 0) << bad;
    EXPECT_NE(run.output.find(source.string() + ": 1 NaN or infinite texels, the first at x 17, y 9"),
              std::string::npos)
        << run.output;
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "nothing written for " << bad;

    const fs::path render = dir / "render.exr";
    run = test::runTool(PRISM_RENDER_PATH,
                        "--env " + source.string() + kRenderSettings + " --out " + render.string());
    EXPECT_NE(run.exitCode, 0) << bad;
    EXPECT_NE(run.output.find("1 NaN or infinite texels"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(render));
  }
}

TEST(HostilePixelsTool, NonFiniteZeroReplacesThemAndEveryOutputIsFinite) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (const float bad : {nan, inf, -inf}) {
    const fs::path dir = outputDir("replaced");
    const fs::path source = writeSky(dir, sky(bad));
    const fs::path out = dir / "bake";
    test::ToolRun run = test::runTool(PRISM_BAKE_PATH, "--env " + source.string() + kBakeSettings +
                                                           " --non-finite zero --out " + out.string());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("warning: " + source.string() + ": 1 NaN or infinite texels replaced with 0"),
              std::string::npos)
        << run.output;
    test::expectFiniteOutputs(out, true);

    const fs::path render = dir / "render.exr";
    run = test::runTool(PRISM_RENDER_PATH, "--env " + source.string() + kRenderSettings +
                                               " --non-finite zero --out " + render.string());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto image = loadImage(render);
    ASSERT_TRUE(image.ok()) << image.error().message;
    for (const float value : image->pixels) ASSERT_TRUE(std::isfinite(value) && value >= 0.0f);
  }
}

TEST(HostilePixelsTool, NegativeRadianceIsClampedWithACount) {
  // Before the policy a negative texel flowed into every level and darkened renders.
  const fs::path dir = outputDir("negative");
  ImageRgba32f image = sky(-50.0f);
  image.at(3, 3)[1] = -0.01f;  // a lossy codec's slightly negative texel
  const fs::path source = writeSky(dir, image);
  const fs::path out = dir / "bake";
  test::ToolRun run =
      test::runTool(PRISM_BAKE_PATH, "--env " + source.string() + kBakeSettings + " --out " + out.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("warning: " + source.string() + ": 2 texels with negative radiance clamped to 0"),
            std::string::npos)
      << run.output;
  test::expectFiniteOutputs(out, true);

  const fs::path render = dir / "render.exr";
  run = test::runTool(PRISM_RENDER_PATH,
                      "--env " + source.string() + kRenderSettings + " --out " + render.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("2 texels with negative radiance clamped to 0"), std::string::npos) << run.output;
  const auto rendered = loadImage(render);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message;
  for (const float value : rendered->pixels) ASSERT_TRUE(std::isfinite(value) && value >= 0.0f);
}

TEST(SunBakeTool, SunsPastHalfFloatKeepTheirEnergyInSh9AndTheRoughLevels) {
  for (const float sun : {1e5f, 1e7f, 1e9f}) {
    const fs::path dir = outputDir("sun");
    const ImageRgba32f image = sky(sun);
    const fs::path source = writeSky(dir, image);
    const fs::path out = dir / "bake";
    const test::ToolRun run =
        test::runTool(PRISM_BAKE_PATH, "--env " + source.string() +
                                           " --size 64 --irradiance-size 8 --samples 32 --validation --out " +
                                           out.string());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    test::expectFiniteOutputs(out, true);
    const double expected = test::equirectIntegral(image);
    const double fromSh9 = test::integralFromSh9(test::readSh9(out / "sh9.json"));
    EXPECT_NEAR(fromSh9 / expected, 1.0, 0.01) << "SH9, sun " << sun;
    const auto chain = loadKtx2Cube(out / "specular.ktx2");
    ASSERT_TRUE(chain.ok()) << chain.error().message;
    // The rough levels (roughness >= 0.5) down to 2 x 2: texels hold the prefiltered
    // radiance at their centres, so a level's integral is a quadrature of the source's.
    // At 1 x 1 that quadrature is six points (measured 12.5-15% high under a sun): not a
    // statement about energy, left out.
    for (size_t level = chain->size() / 2; level + 1 < chain->size(); ++level) {
      EXPECT_NEAR(test::cubeIntegral((*chain)[level]) / expected, 1.0, 0.01)
          << "level " << level << ", sun " << sun;
    }
    std::printf("sun %g: SH9 %.5f, levels", sun, fromSh9 / expected);
    for (size_t level = 0; level < chain->size(); ++level)
      std::printf(" %.4f", test::cubeIntegral((*chain)[level]) / expected);
    std::printf("\n");
  }
}

}  // namespace
}  // namespace prism
