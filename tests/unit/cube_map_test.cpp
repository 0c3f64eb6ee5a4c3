// Cube-map face selection (Vulkan spec table), its inverse, texel solid angles, and
// the equirect and sphere-map mappings with their inverses.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <random>

#include "cube_probe.hpp"
#include "math/cube_map.hpp"
#include "math/environment_mapping.hpp"

namespace prism::math {
namespace {

std::vector<glm::vec3> randomDirections(int count, uint32_t seed) {
  return test::randomUnitDirections(count, seed);
}

TEST(CubeMap, LectureExampleFollowsTheVulkanSpec) {
  // R = (-4, 3, -1): |x| is largest, so the -X face. The spec's table gives sc = +rz,
  // tc = -ry, ma = rx: s = (-1/4 + 1)/2 = 0.375, t = (-3/4 + 1)/2 = 0.125.
  const CubeCoord coord = cubeCoordFromDirection({-4.0f, 3.0f, -1.0f});
  EXPECT_EQ(coord.face, CubeFace::NegativeX);
  EXPECT_FLOAT_EQ(coord.s, 0.375f);
  EXPECT_FLOAT_EQ(coord.t, 0.125f);
  // The lecture's simplified remap, s = 1/2 + y/2 and t = 1/2 + z/2 on the direction
  // divided by |ma|, gives (0.875, 0.375): it ignores the spec's per-face sign and axis
  // choices (it has t growing upward with +y and uses z unflipped). Prism follows the
  // spec because that is what texture(samplerCube, d) does in hardware: a capture laid
  // out by the lecture's rule would come back mirrored and rotated.
  const glm::vec3 scaled = glm::vec3(-4.0f, 3.0f, -1.0f) / 4.0f;
  EXPECT_FLOAT_EQ(0.5f + scaled.y / 2.0f, 0.875f);
  EXPECT_FLOAT_EQ(0.5f + scaled.z / 2.0f, 0.375f);
}

TEST(CubeMap, FaceCentresAndAxes) {
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (uint32_t face = 0; face < 6; ++face) {
    const CubeCoord coord = cubeCoordFromDirection(axes[face]);
    EXPECT_EQ(uint32_t(coord.face), face);
    EXPECT_FLOAT_EQ(coord.s, 0.5f);
    EXPECT_FLOAT_EQ(coord.t, 0.5f);
  }
  // Spec table spot checks: +X face, s grows towards -Z and t towards -Y.
  EXPECT_GT(cubeCoordFromDirection({1.0f, 0.0f, -0.5f}).s, 0.5f);
  EXPECT_GT(cubeCoordFromDirection({1.0f, -0.5f, 0.0f}).t, 0.5f);
  // +Y face: s towards +X, t towards +Z. -Z face: s towards -X.
  EXPECT_GT(cubeCoordFromDirection({0.5f, 1.0f, 0.0f}).s, 0.5f);
  EXPECT_GT(cubeCoordFromDirection({0.0f, 1.0f, 0.5f}).t, 0.5f);
  EXPECT_GT(cubeCoordFromDirection({-0.5f, 0.0f, -1.0f}).s, 0.5f);
}

TEST(CubeMap, RoundTripsManyDirections) {
  for (const glm::vec3& d : randomDirections(100000, 7)) {
    const glm::vec3 back = directionFromCubeCoord(cubeCoordFromDirection(d));
    ASSERT_LT(glm::length(back - d), 1e-6f) << d.x << " " << d.y << " " << d.z;
  }
}

TEST(CubeMap, RoundTripsEveryFaceAndEdge) {
  constexpr int kSteps = 64;
  for (uint32_t face = 0; face < 6; ++face) {
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; j <= kSteps; ++j) {
        const CubeCoord coord{CubeFace(face), float(i) / kSteps, float(j) / kSteps};
        const glm::vec3 d = directionFromCubeCoord(coord);
        const CubeCoord again = cubeCoordFromDirection(d);
        // On an edge the direction belongs to two faces: compare directions, not faces.
        ASSERT_LT(glm::length(directionFromCubeCoord(again) - d), 1e-6f) << face << " " << i << " " << j;
        if (i > 0 && i < kSteps && j > 0 && j < kSteps) {
          ASSERT_EQ(uint32_t(again.face), face);
          ASSERT_NEAR(again.s, coord.s, 1e-6f);
          ASSERT_NEAR(again.t, coord.t, 1e-6f);
        }
      }
    }
  }
}

TEST(CubeMap, TexelSolidAnglesSumToFourPi) {
  for (uint32_t size : {1u, 2u, 7u, 32u, 128u}) {
    double total = 0.0;
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) total += cubeTexelSolidAngle(x, y, size);
    }
    EXPECT_NEAR(6.0 * total, 4.0 * glm::pi<double>(), 1e-9) << size;
  }
  // Corner texels subtend less than centre texels.
  EXPECT_LT(cubeTexelSolidAngle(0, 0, 16), cubeTexelSolidAngle(8, 8, 16));
}

TEST(Equirect, ConventionAndRoundTrip) {
  EXPECT_NEAR(equirectFromDirection({0, 0, -1}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(equirectFromDirection({0, 0, -1}).y, 0.5f, 1e-6f);
  EXPECT_NEAR(equirectFromDirection({1, 0, 0}).x, 0.75f, 1e-6f);
  EXPECT_NEAR(equirectFromDirection({-1, 0, 0}).x, 0.25f, 1e-6f);
  EXPECT_NEAR(equirectFromDirection({0, 1, 0}).y, 0.0f, 1e-6f);
  EXPECT_NEAR(equirectFromDirection({0, -1, 0}).y, 1.0f, 1e-6f);
  for (const glm::vec3& d : randomDirections(20000, 11)) {
    const glm::vec3 back = directionFromEquirect(equirectFromDirection(d));
    ASSERT_LT(glm::length(back - d), 1e-5f);  // float acos loses digits near the poles
  }
}

TEST(SphereMap, ConventionAndRoundTrip) {
  const glm::vec2 centre = sphereMapFromDirection({0, 0, 1});
  EXPECT_NEAR(centre.x, 0.5f, 1e-6f);
  EXPECT_NEAR(centre.y, 0.5f, 1e-6f);
  const glm::vec2 up = sphereMapFromDirection({0, 1, 0});  // half-way to the rim, upward
  EXPECT_NEAR(up.x, 0.5f, 1e-6f);
  EXPECT_NEAR(up.y, 0.5f - 0.5f * std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(glm::length(directionFromSphereMap({0.5f, 0.0f}) - glm::vec3(0, 0, -1)), 0.0f, 1e-6f);
  for (const glm::vec3& d : randomDirections(20000, 13)) {
    if (d.z < -0.999f) continue;  // the rim: every point of it is -Z
    const glm::vec3 back = directionFromSphereMap(sphereMapFromDirection(d));
    ASSERT_LT(glm::length(back - d), 5e-5f) << d.x << " " << d.y << " " << d.z;
  }
}

}  // namespace
}  // namespace prism::math

#include "math/capture_camera.hpp"

namespace prism::math {
namespace {

TEST(CaptureCamera, EachFaceShowsWhatTheCubeSamplesThere) {
  const glm::vec3 probe(0.5f, 1.5f, -2.0f);
  for (const glm::vec3& d : randomDirections(5000, 17)) {
    const CubeCoord coord = cubeCoordFromDirection(d);
    const glm::mat4 viewProjection = cubeFaceViewProjection(coord.face, probe, 0.1f, 100.0f);
    const glm::vec4 clip = viewProjection * glm::vec4(probe + 3.0f * d, 1.0f);
    ASSERT_GT(clip.w, 0.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    // Vulkan viewport: framebuffer x = (ndc.x + 1) / 2 * width, y = (ndc.y + 1) / 2 * height.
    ASSERT_NEAR(0.5f * (ndc.x + 1.0f), coord.s, 1e-5f);
    ASSERT_NEAR(0.5f * (ndc.y + 1.0f), coord.t, 1e-5f);
    ASSERT_GT(ndc.z, 0.0f);
    ASSERT_LT(ndc.z, 1.0f);
  }
  // Depth: near plane at 0, far plane at 1.
  const glm::mat4 vp = cubeFaceViewProjection(CubeFace::PositiveZ, glm::vec3(0), 0.5f, 50.0f);
  const glm::vec4 nearPoint = vp * glm::vec4(0, 0, 0.5f, 1), farPoint = vp * glm::vec4(0, 0, 50.0f, 1);
  EXPECT_NEAR(nearPoint.z / nearPoint.w, 0.0f, 1e-6f);
  EXPECT_NEAR(farPoint.z / farPoint.w, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace prism::math
