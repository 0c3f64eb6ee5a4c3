// Photographed HDRIs (Debian's blender-data: city with a small sun 30,000x its mean and
// 299 slightly negative texels, courtyard's soft daylight, sunset) through prism-bake and
// prism-render as a user runs them: the hostile-pixel policy's warning, every output
// finite, and the bake keeping the photograph's energy (the cube exactly, SH9 and the
// rough levels). The other five HDRIs of the package are left alone: they judge Prism
// from outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bake_outputs.hpp"
#include "image_diff.hpp"
#include "photo_reference.hpp"
#include "prism/image.hpp"
#include "prism/image/ktx2.hpp"
#include "prism/image/radiance_policy.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

const fs::path kWorlds = "/usr/share/blender/datafiles/studiolights/world";

class RealHdriTool : public testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    source_ = kWorlds / (std::string(GetParam()) + ".exr");
    if (!fs::exists(source_))
      GTEST_FAIL() << source_ << " is missing: third_party/install-deps.sh installs blender-data";
    out_ = fs::path(test::testOutputDir()) / "real_hdri" / GetParam();
    fs::remove_all(out_);
    fs::create_directories(out_);
  }
  fs::path source_, out_;
};

TEST_P(RealHdriTool, BakeKeepsThePhotographsEnergyAndWritesOnlyFiniteValues) {
  const test::ToolRun run =
      test::runTool(PRISM_BAKE_PATH, "--env " + source_.string() +
                                         " --size 128 --irradiance-size 16 --samples 64 --validation --out " +
                                         (out_ / "bake").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  // The same policy on the CPU says what the tool must have reported and what it baked.
  auto image = loadImage(source_);
  ASSERT_TRUE(image.ok()) << image.error().message;
  const auto repairs = applyRadiancePolicy(*image, source_.string());
  ASSERT_TRUE(repairs.ok()) << repairs.error().message;
  if (repairs->negative > 0) {
    EXPECT_NE(
        run.output.find(std::to_string(repairs->negative) + " texels with negative radiance clamped to 0"),
        std::string::npos)
        << run.output;
  }
  if (std::string(GetParam()) == "city") {
    EXPECT_EQ(repairs->negative, 299u);
  }
  test::expectFiniteOutputs(out_ / "bake", true);

  const double expected = test::equirectIntegral(*image);
  const auto chain = loadKtx2Cube(out_ / "bake" / "specular.ktx2");
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_NEAR(test::cubeIntegral((*chain)[0]) / expected, 1.0, 0.002) << "the cube";
  const double fromSh9 = test::integralFromSh9(test::readSh9(out_ / "bake" / "sh9.json"));
  EXPECT_NEAR(fromSh9 / expected, 1.0, 0.005) << "SH9";
  for (size_t level = chain->size() / 2; level + 1 < chain->size(); ++level) {
    EXPECT_NEAR(test::cubeIntegral((*chain)[level]) / expected, 1.0, 0.01) << "level " << level;
  }
  std::printf("%s: cube %.5f, SH9 %.5f of the source's integral\n", GetParam(),
              test::cubeIntegral((*chain)[0]) / expected, fromSh9 / expected);
}

TEST_P(RealHdriTool, RenderIsFiniteAndNonNegative) {
  // Negative radiance left in the environment turned 41% of a render black.
  const fs::path render = out_ / "render.exr";
  const test::ToolRun run =
      test::runTool(PRISM_RENDER_PATH,
                    "--env " + source_.string() +
                        " --scene default --size 96x54 --cube-size 64 --tonemap none --validation --out " +
                        render.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto image = loadImage(render);
  ASSERT_TRUE(image.ok()) << image.error().message;
  size_t black = 0;
  for (size_t i = 0; i < image->pixels.size(); ++i) {
    ASSERT_TRUE(std::isfinite(image->pixels[i]) && image->pixels[i] >= 0.0f) << "value " << i;
    if (i % 4 == 1 && image->pixels[i] <= 0.0f) ++black;
  }
  EXPECT_LT(black, image->pixels.size() / 4 / 100) << "pixels with no green at all";
}

// A default bake of the photograph against brute-force integrals of its full-resolution
// pixels (the hostile-pixel policy applied to the CPU copy too). Irradiance: under 0.5%
// relative RMS. Specular: under 2% at level 1 and 1% from level 2 (the smooth levels near a
// sun and on fine detail, courtyard, were 3-6% by filtered importance sampling).
TEST_P(RealHdriTool, DefaultBakeMatchesTheBruteForceIntegralsOfThePhotograph) {
  const test::ToolRun run = test::runTool(
      PRISM_BAKE_PATH, "--env " + source_.string() + " --validation --out " + (out_ / "bake").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  auto image = loadImage(source_);
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_TRUE(applyRadiancePolicy(*image, source_.string()).ok());
  const std::vector<test::PhotoPixel> pixels = test::photoPixels(*image);

  const auto irradiance = loadExrCube(out_ / "bake" / "irradiance.exr");
  ASSERT_TRUE(irradiance.ok()) << irradiance.error().message;
  const auto [rms, worst] = test::photoIrradianceError(*irradiance, pixels);
  std::printf("%s: irradiance %u^2 a face, relative RMS %.3f%%, worst texel %.3f%%\n", GetParam(),
              irradiance->size, 100.0 * rms, 100.0 * worst);
  EXPECT_LT(rms, 0.005) << "irradiance";

  const auto chain = loadKtx2Cube(out_ / "bake" / "specular.ktx2");
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  const uint32_t levels = uint32_t(chain->size());
  std::printf("%s: specular relative RMS per level:", GetParam());
  for (uint32_t level = 1; level < levels; ++level) {
    const double error = test::photoSpecularError((*chain)[level], level, levels, pixels);
    std::printf(" L%u %.2f%%", level, 100.0 * error);
    const double bound = level == 1 ? 0.02 : 0.01;
    EXPECT_LT(error, bound) << "level " << level;
  }
  std::printf("\n");
}

INSTANTIATE_TEST_SUITE_P(BlenderData, RealHdriTool, testing::Values("city", "courtyard", "sunset"));

}  // namespace
}  // namespace prism
