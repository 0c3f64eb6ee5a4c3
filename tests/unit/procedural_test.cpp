// Procedural noise and 3D textures on the CPU (the references the GPU tests compare with):
// gradient noise vanishes on the lattice, value noise takes the lattice values there, both
// are continuous and bounded; fBm and the patterns stay in range; a baked volume sampled at
// a voxel centre returns that voxel, and sampling repeats.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "math/procedural.hpp"
#include "scene/volume_texture.hpp"

namespace prism {
namespace {

TEST(Procedural, NoiseTakesItsLatticeValuesAndIsContinuous) {
  for (int32_t i = -3; i <= 3; ++i) {
    const glm::vec3 lattice(float(i), float(2 - i), float(i * 3));
    EXPECT_FLOAT_EQ(math::gradientNoise(lattice), 0.0f);
    EXPECT_FLOAT_EQ(math::valueNoise(lattice), float(math::latticeHash(i, 2 - i, i * 3) >> 8) / 16777215.0f);
  }
  float lo = 1e9f, hi = -1e9f, largestStep = 0.0f;
  glm::vec3 previous(0.05f, 0.3f, 0.7f);
  for (int step = 1; step < 4000; ++step) {
    const glm::vec3 p = glm::vec3(0.05f, 0.3f, 0.7f) + float(step) * glm::vec3(0.0031f, 0.0017f, 0.0023f);
    const float n = math::gradientNoise(p);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    largestStep = std::max(largestStep, std::abs(n - math::gradientNoise(previous)));
    const float v = math::valueNoise(p);
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
    previous = p;
  }
  EXPECT_GT(hi - lo, 0.8f) << "it varies";
  EXPECT_LE(std::max(-lo, hi), 1.0f);
  EXPECT_LT(largestStep, 0.02f) << "no jumps between steps of 0.004";
}

TEST(Procedural, PatternsStayInTheUnitRange) {
  for (uint32_t pattern = 1; pattern <= 6; ++pattern) {
    for (int i = 0; i < 500; ++i) {
      const glm::vec3 p(std::sin(float(i)) * 7.0f, float(i) * 0.037f - 9.0f,
                        std::cos(float(i) * 1.3f) * 5.0f);
      const float t = math::patternValue(pattern, p, 5);
      EXPECT_GE(t, 0.0f) << "pattern " << pattern;
      EXPECT_LE(t, 1.0f) << "pattern " << pattern;
    }
  }
  EXPECT_EQ(math::patternValue(1, {0.5f, 0.5f, 0.5f}, 1), 0.0f);
  EXPECT_EQ(math::patternValue(1, {1.5f, 0.5f, 0.5f}, 1), 1.0f);
  EXPECT_EQ(math::patternValue(1, {-0.5f, 0.5f, 0.5f}, 1), 1.0f);
}

TEST(Procedural, BakedVolumeSamplesItsVoxelsAndRepeats) {
  const scene::ProceduralTexture wood{
      scene::Pattern::Wood, {0.7f, 0.4f, 0.2f}, {0.3f, 0.15f, 0.05f}, 4.0f, 3};
  const scene::Volume volume = scene::bakeVolume(wood, 8);
  ASSERT_EQ(volume.voxels.size(), 512u);
  const glm::vec3 centre = (glm::vec3(3, 5, 6) + 0.5f) / 8.0f;
  const glm::vec4 voxel = volume.voxels[(6 * 8 + 5) * 8 + 3];
  EXPECT_LT(glm::length(scene::sampleVolume(volume, centre) - voxel), 1e-6f);
  EXPECT_LT(glm::length(glm::vec3(voxel) - scene::proceduralColor(wood, centre)), 1e-6f);
  EXPECT_LT(glm::length(scene::sampleVolume(volume, centre + glm::vec3(1, -2, 3)) - voxel), 1e-5f);
  // Halfway between two voxels: their mean.
  const glm::vec4 next = volume.voxels[(6 * 8 + 5) * 8 + 4];
  EXPECT_LT(
      glm::length(scene::sampleVolume(volume, centre + glm::vec3(0.5f / 8, 0, 0)) - 0.5f * (voxel + next)),
      1e-5f);
}

}  // namespace
}  // namespace prism
