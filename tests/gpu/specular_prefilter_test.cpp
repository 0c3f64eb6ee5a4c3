// The GGX specular chain against a brute-force CPU integral over every source texel
// (two environments: a sky with a small very bright sun and a high-frequency checker),
// and the white furnace (every level of a constant environment is that constant).
#include "passes/specular_prefilter.hpp"

#include <cmath>

#include "gpu_fixture.hpp"
#include "graph/texture_io.hpp"
#include "math/ggx.hpp"
#include "specular_study.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

constexpr uint32_t kSize = 64, kLevels = 7;
constexpr uint32_t kDefaultSamples = passes::SpecularSettings::kDefaultSamples;

class SpecularPrefilterTest : public test::GpuTest {
 protected:
  // Runs the chain and checks each level's RMS relative error against the brute force.
  void expectLevelsMatch(const CubeRgba32f& source, const passes::SpecularSettings& settings, double limit,
                         test::Probes where = test::Probes::Anywhere) {
    auto run = test::runSpecularChain(context(), source, kLevels, settings);
    ASSERT_TRUE(run.ok()) << run.error().message;
    auto rms = test::levelErrors(state(), source, run->chain, kLevels, 200, where);
    ASSERT_TRUE(rms.ok()) << rms.error().message;
    for (uint32_t level = 1; level < kLevels; ++level) {
      std::cout << "[ prism    ] level " << level << " (roughness " << math::roughnessForMip(level, kLevels)
                << "): RMS relative error " << (*rms)[level] * 100.0 << "%\n";
      EXPECT_LT((*rms)[level], limit) << "level " << level;
    }
  }
};

TEST_F(SpecularPrefilterTest, WhiteFurnaceAtEveryLevel) {
  const CubeRgba32f source = test::cubeFromDirections(
      kSize, [](const glm::vec3&) { return glm::vec3(1.0f); }, test::Precision::Half);
  auto run = test::runSpecularChain(context(), source, kLevels, {});
  ASSERT_TRUE(run.ok()) << run.error().message;
  for (uint32_t level = 0; level < kLevels; ++level) {
    for (uint32_t face = 0; face < 6; ++face) {
      auto texels = graph::readFloatTexture(state(), run->chain, level, face);
      ASSERT_TRUE(texels.ok());
      for (size_t i = 0; i < texels->pixels.size(); i += 4) {
        ASSERT_NEAR(texels->pixels[i], 1.0f, 0.005f) << "level " << level << " face " << face;
      }
    }
  }
}

TEST_F(SpecularPrefilterTest, SkyWithABrightSunMatchesTheBruteForceIntegral) {
  // Bounds are 2x the worst level this code measures on lavapipe (here 0.14%), not round
  // numbers: a GGX alpha 10% off passed a 2% bound at 1.85% (issue 29's mutation round).
  expectLevelsMatch(test::skyWithSun(kSize), {}, 0.003);
}

TEST_F(SpecularPrefilterTest, HighFrequencyCheckerMatchesTheBruteForceIntegral) {
  expectLevelsMatch(test::highFrequencyChecker(kSize), {}, 0.0045);  // measured 0.22%
}

// No seams: the texels along the faces' edges (where lookups cross to the next face) are
// as close to the brute force as anywhere.
TEST_F(SpecularPrefilterTest, FaceEdgesMatchTheBruteForceIntegral) {
  expectLevelsMatch(test::skyWithSun(kSize), {}, 0.003, test::Probes::FaceEdges);  // measured 0.13%
}

TEST_F(SpecularPrefilterTest, PlainImportanceSamplingConvergesToTheSameIntegral) {
  // Checks the estimator and the reference against each other on a smooth sky: 4,096
  // samples, mip 0 only.
  const CubeRgba32f sky = test::cubeFromDirections(
      kSize,
      [](const glm::vec3& d) {
        const float up = std::max(0.0f, d.y);
        return glm::vec3(0.2f + 1.5f * up, 0.3f + up, 0.5f + 0.8f * up * up);
      },
      test::Precision::Half);
  passes::SpecularSettings plain;
  plain.samplesPerLevel = {4096};
  plain.filtered = false;
  expectLevelsMatch(sky, plain, 0.001);  // measured 0.038%
}

TEST_F(SpecularPrefilterTest, BadSettingsFailTheCompileNamingThePass) {
  passes::SpecularSettings settings;
  settings.tileRadius = 0.0f;
  auto run = test::runSpecularChain(context(), test::uniformCube(8, glm::vec3(1.0f)), 4, settings);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("pass 'specular.level0'"), std::string::npos) << run.error().message;
  EXPECT_NE(run.error().message.find("tileRadius must be finite and above 0"), std::string::npos)
      << run.error().message;
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

TEST(SpecularSettings, ProblemNamesEachAbsurdSetting) {
  EXPECT_EQ(passes::SpecularSettings{}.problem(), "");
  const auto problemWith = [](auto change) {
    passes::SpecularSettings settings;
    change(settings);
    return settings.problem();
  };
  EXPECT_NE(problemWith([](auto& s) { s.samples = 0; }).find("sample counts"), std::string::npos);
  EXPECT_NE(problemWith([](auto& s) {
              s.samplesPerLevel = {64, 0};
            }).find("sample counts"),
            std::string::npos);
  EXPECT_NE(problemWith([](auto& s) { s.samples = passes::SpecularSettings::kMaxSamples + 1; }).find("65536"),
            std::string::npos);
  EXPECT_NE(problemWith([](auto& s) { s.lodBias = NAN; }).find("lodBias"), std::string::npos);
  EXPECT_NE(problemWith([](auto& s) { s.tileRoughness = NAN; }).find("tileRoughness"), std::string::npos);
  EXPECT_NE(problemWith([](auto& s) { s.tileRadius = INFINITY; }).find("tileRadius"), std::string::npos);
  EXPECT_EQ(problemWith([](auto& s) { s.tileRoughness = 2.0f; }), "");  // > 1: no tile levels, allowed
}

TEST(SpecularSettings, SamplesDoubleALevelUpTo4xOrFollowTheListGiven) {
  passes::SpecularSettings settings;
  EXPECT_EQ(settings.samplesFor(1), passes::SpecularSettings::kDefaultSamples);
  EXPECT_EQ(settings.samplesFor(2), 2 * passes::SpecularSettings::kDefaultSamples);  // doubles a level
  EXPECT_EQ(settings.samplesFor(5), 4 * passes::SpecularSettings::kDefaultSamples);  // up to 4x
  settings.samplesPerLevel = {64, 128};
  EXPECT_EQ(settings.samplesFor(1), 64u);
  EXPECT_EQ(settings.samplesFor(2), 128u);
  EXPECT_EQ(settings.samplesFor(7), 128u);
}

}  // namespace
}  // namespace prism
