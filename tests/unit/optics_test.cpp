// The CPU references of the forward pass: Snell's law, total internal reflection, the
// exact dielectric Fresnel term, dispersion IORs, the tonemap operators and the camera.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

#include "math/optics.hpp"
#include "prism/math/tonemap.hpp"
#include "prism/math/view_camera.hpp"

namespace prism::math {
namespace {

constexpr float kDegrees = 3.14159265f / 180.0f;

glm::vec3 incidentAt(float degrees) {  // towards a surface with normal +Y, in the xy plane
  return {std::sin(degrees * kDegrees), -std::cos(degrees * kDegrees), 0.0f};
}

TEST(Optics, RefractionObeysSnellsLaw) {
  const glm::vec3 n(0, 1, 0);
  for (const float ior : {ior::kWater, ior::kGlass, ior::kSapphire, ior::kDiamond}) {
    for (const float degrees : {0.0f, 10.0f, 30.0f, 60.0f, 89.0f}) {
      const auto t = refractDirection(incidentAt(degrees), n, 1.0f / ior);
      ASSERT_TRUE(t.has_value());
      EXPECT_NEAR(glm::length(*t), 1.0f, 1e-5f);
      const float sinT = std::sqrt(t->x * t->x + t->z * t->z);
      EXPECT_NEAR(std::sin(degrees * kDegrees), ior * sinT, 1e-5f) << "n1 sin(i) = n2 sin(t)";
      EXPECT_LT(t->y, 0.0f);
    }
  }
}

TEST(Optics, TotalInternalReflectionBeyondTheCriticalAngle) {
  const glm::vec3 n(0, 1, 0);
  const float critical = std::asin(1.0f / ior::kGlass) / kDegrees;  // 41.8 degrees
  EXPECT_TRUE(refractDirection(incidentAt(critical - 0.5f), n, ior::kGlass).has_value());
  EXPECT_FALSE(refractDirection(incidentAt(critical + 0.5f), n, ior::kGlass).has_value());
  EXPECT_FLOAT_EQ(fresnelDielectric(std::cos((critical + 0.5f) * kDegrees), ior::kGlass), 1.0f);
  const glm::vec3 r = reflectDirection(incidentAt(30.0f), n);
  EXPECT_NEAR(r.x, std::sin(30.0f * kDegrees), 1e-6f);
  EXPECT_NEAR(r.y, std::cos(30.0f * kDegrees), 1e-6f);
}

TEST(Optics, FresnelAtNormalAndGrazingIncidenceAndReciprocity) {
  for (const float ior : {ior::kWater, ior::kGlass, ior::kDiamond}) {
    const float f0 = std::pow((ior - 1.0f) / (ior + 1.0f), 2.0f);
    EXPECT_NEAR(fresnelDielectric(1.0f, 1.0f / ior), f0, 1e-6f);
    EXPECT_NEAR(fresnelDielectric(1.0f, ior), f0, 1e-6f) << "the same from inside";
    EXPECT_GT(fresnelDielectric(0.001f, 1.0f / ior), 0.98f) << "grazing";
    // Light refracting in at i leaves at t with the same reflectance.
    const float cosI = std::cos(50.0f * kDegrees);
    const auto t = refractDirection(incidentAt(50.0f), {0, 1, 0}, 1.0f / ior);
    EXPECT_NEAR(fresnelDielectric(cosI, 1.0f / ior), fresnelDielectric(-t->y, ior), 1e-5f);
  }
  EXPECT_NEAR(fresnelDielectric(1.0f, 1.0f / ior::kGlass), 0.04f, 1e-6f);
}

TEST(Optics, DispersionIorsFollowTheAbbeNumber) {
  const float abbe = 40.0f;
  const glm::vec3 iors = dispersionIors(1.5f, 20.0f / abbe);
  EXPECT_FLOAT_EQ(iors.g, 1.5f);
  EXPECT_NEAR((iors.g - 1.0f) / (iors.b - iors.r), abbe, 1e-3f) << "V = (n_d - 1) / (n_F - n_C)";
  EXPECT_EQ(dispersionIors(1.5f, 0.0f), glm::vec3(1.5f));
}

TEST(Tonemap, OperatorsMapZeroToBlackAndStayInRange) {
  for (const Tonemap mapping : {Tonemap::Aces, Tonemap::Reinhard, Tonemap::Neutral}) {
    EXPECT_NEAR(tonemap(mapping, glm::vec3(0.0f)).g, 0.0f, 1e-3f);
    float previous = -1.0f;
    for (float x = 0.0f; x < 100.0f; x = x * 1.5f + 0.01f) {
      const float y = tonemap(mapping, glm::vec3(x)).g;
      EXPECT_GE(y, previous) << "monotonic at " << x;
      EXPECT_LE(y, 1.0f);
      previous = y;
    }
    EXPECT_GT(previous, 0.95f) << "bright goes to white";
  }
  EXPECT_FLOAT_EQ(tonemap(Tonemap::Reinhard, glm::vec3(1.0f)).r, 0.5f);
  EXPECT_FLOAT_EQ(tonemap(Tonemap::None, glm::vec3(3.0f)).r, 3.0f);
  EXPECT_NEAR(tonemap(Tonemap::Neutral, glm::vec3(0.5f)).r, 0.46f, 1e-6f) << "mid grey keeps all but the toe";
  EXPECT_EQ(tonemapFromName("neutral"), Tonemap::Neutral);
  EXPECT_FALSE(tonemapFromName("filmic").has_value());
}

TEST(ViewCamera, LookAtCentresTheTargetAndMapsDepthZeroToOne) {
  const ViewCamera camera = lookAtCamera({1, 2, 5}, {0, 1, 0}, 0.8f, 1.5f, 0.1f, 50.0f);
  auto clip = [&](const glm::vec3& p) {
    const glm::vec4 c = camera.viewProjection() * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
  };
  const glm::vec3 centre = clip({0, 1, 0});
  EXPECT_NEAR(centre.x, 0.0f, 1e-5f);
  EXPECT_NEAR(centre.y, 0.0f, 1e-5f);
  EXPECT_LT(clip({0, 1.5f, 0}).y, 0.0f) << "up is towards the top of the image (Vulkan clip y down)";
  const glm::vec3 forward = glm::normalize(glm::vec3(0, 1, 0) - camera.eye);
  EXPECT_NEAR(clip(camera.eye + forward * 0.1f).z, 0.0f, 1e-4f);
  EXPECT_NEAR(clip(camera.eye + forward * 50.0f).z, 1.0f, 1e-4f);
}

}  // namespace
}  // namespace prism::math
