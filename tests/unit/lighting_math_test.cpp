// The CPU references of the prefiltered-lighting passes, on analytic cases: SH9 of a
// constant and of a linear environment, GGX sampling normalisation, and the split-sum
// BRDF's white-furnace behaviour.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

#include "cube_probe.hpp"
#include "math/cube_map.hpp"
#include "math/ggx.hpp"
#include "prism/math/sh9.hpp"
#include "test_cubes.hpp"

namespace prism::math {
namespace {

constexpr double kPi = glm::pi<double>();

TEST(Sh9, ConstantEnvironmentIsAWhiteFurnace) {
  const Sh9 sh = projectCube(test::cubeFromDirections(32, [](const glm::vec3&) { return glm::vec3(1.0f); }));
  EXPECT_NEAR(sh.coefficients[0].x, 2.0 * std::sqrt(kPi), 1e-4);  // integral of Y00
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(sh.coefficients[i].x, 0.0, 1e-6) << i;
  for (const glm::vec3& n : test::randomUnitDirections(100, 3)) {
    EXPECT_NEAR(shIrradiance(sh, glm::dvec3(n)).x, kPi, 1e-3 * kPi);
  }
}

TEST(Sh9, LinearEnvironmentIsExactInBandOne) {
  // L(d) = d.z: only L10 = 0.488603 * 4pi/3; E(n) = 2pi/3 n.z exactly.
  const Sh9 sh = projectCube(test::cubeFromDirections(64, [](const glm::vec3& d) { return glm::vec3(d.z); }));
  EXPECT_NEAR(sh.coefficients[2].x, 0.488603 * 4.0 * kPi / 3.0, 1e-3);
  for (int i : {0, 1, 3, 4, 5, 6, 7, 8}) EXPECT_NEAR(sh.coefficients[i].x, 0.0, 1e-5) << i;
  for (const glm::vec3& n : test::randomUnitDirections(100, 4)) {
    EXPECT_NEAR(shIrradiance(sh, glm::dvec3(n)).x, 2.0 * kPi / 3.0 * n.z, 2e-3);
  }
}

TEST(Ggx, MipRoughnessMappingRoundTrips) {
  EXPECT_FLOAT_EQ(roughnessForMip(0, 9), 0.0f);
  EXPECT_FLOAT_EQ(roughnessForMip(8, 9), 1.0f);
  for (uint32_t mip = 0; mip < 9; ++mip)
    EXPECT_FLOAT_EQ(mipForRoughness(roughnessForMip(mip, 9), 9), float(mip));
}

TEST(Ggx, DistributionIsNormalisedAndSamplesFollowIt) {
  for (const float alpha : {0.05f, 0.3f, 0.8f}) {
    // integral of D(h) cos over the hemisphere = 1 (midpoint rule in theta).
    double integral = 0.0;
    constexpr int kSteps = 20000;
    for (int i = 0; i < kSteps; ++i) {
      const double theta = (i + 0.5) / kSteps * 0.5 * kPi;
      integral += ggxDistribution(float(std::cos(theta)), alpha) * std::cos(theta) * std::sin(theta) * 2.0 *
                  kPi * (0.5 * kPi / kSteps);
    }
    EXPECT_NEAR(integral, 1.0, 2e-3) << alpha;
    // Importance samples: the mean of n.h matches the distribution's.
    double sampled = 0.0, expected = 0.0;
    constexpr uint32_t kSamples = 4096;
    for (uint32_t i = 0; i < kSamples; ++i) {
      sampled += importanceSampleGgx(hammersley(i, kSamples), alpha, glm::vec3(0, 0, 1)).z;
    }
    for (int i = 0; i < kSteps; ++i) {
      const double theta = (i + 0.5) / kSteps * 0.5 * kPi;
      expected += std::cos(theta) * ggxDistribution(float(std::cos(theta)), alpha) * std::cos(theta) *
                  std::sin(theta) * 2.0 * kPi * (0.5 * kPi / kSteps);
    }
    EXPECT_NEAR(sampled / kSamples, expected, 5e-3) << alpha;
  }
}

TEST(Ggx, SplitSumIsAWhiteFurnaceWhenSmoothAndLosesEnergyWhenRough) {
  const glm::vec2 smooth = integrateSpecularBrdf(1.0f, 0.02f, 1024);
  EXPECT_NEAR(smooth.x + smooth.y, 1.0f, 0.01f) << "F0 = F90 = 1, smooth: all light comes back";
  float previous = 1.01f;
  for (const float roughness : {0.2f, 0.5f, 0.8f, 1.0f}) {
    const glm::vec2 ab = integrateSpecularBrdf(0.7f, roughness, 1024);
    EXPECT_GT(ab.x, 0.0f);
    EXPECT_GE(ab.y, 0.0f);
    EXPECT_LE(ab.x + ab.y, previous) << "single scattering loses more energy as roughness grows";
    previous = ab.x + ab.y;
  }
  EXPECT_LT(previous, 0.9f) << "at roughness 1 the missing multi-scatter energy is visible";
}

}  // namespace
}  // namespace prism::math
