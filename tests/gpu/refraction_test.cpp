// Refraction through the forward pass against Snell's law: a flat surface seen at known
// angles in an environment that stores each direction d as its colour (0.5 + 0.5 d), so the pixel at
// the image centre spells out the direction the shader looked up. Beyond the critical
// angle (from inside the dense medium) it is the mirror direction; at normal incidence
// the Fresnel reflectance is ((n - 1) / (n + 1))^2.
#include <glm/geometric.hpp>

#include <cmath>

#include "forward_scenes.hpp"
#include "gpu_fixture.hpp"
#include "math/optics.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

constexpr uint32_t kSize = 33;  // odd: the centre pixel's ray goes through the look-at point
constexpr float kDegrees = 3.14159265f / 180.0f;

// A 6 x 6 quad through the origin facing +Y, seen from both sides.
scene::Scene surface(const scene::Material& material) {
  scene::Scene scene;
  scene.materials.push_back(material);
  scene.materials.back().doubleSided = true;
  scene::MeshBuilder builder(scene);
  builder.quad({-3, 0, 3}, {6, 0, 0}, {0, 0, -6}, 0);
  builder.finish("surface");
  return scene;
}

// The classic model with only its transmitted term: the pixel is env(refract(-V, N)).
scene::Material refractOnly(float ior) {
  scene::Material m;
  m.model = scene::ShadingModel::Classic;
  m.ior = ior;
  m.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f, .reflection = 0.0f, .transmission = 1.0f};
  return m;
}

struct Looked {
  glm::vec3 direction;  // what the centre pixel's colour spells
  glm::vec3 incident;   // the centre pixel's view ray
};

class RefractionTest : public test::ForwardRenderTest {
 protected:
  // Views the surface from `side` (+1 above, -1 below) at `incidence` radians from its normal.
  Looked lookAt(const scene::Material& material, float incidence, float side);
};

Looked RefractionTest::lookAt(const scene::Material& material, float incidence, float side) {
  // Offset into positive radiance (the prefilter chain's tiles weigh by luminance).
  static const CubeRgba32f directions = test::cubeFromDirections(
      32, [](const glm::vec3& d) { return 0.5f + 0.5f * d; }, test::Precision::Float);
  const glm::vec3 eye = 3.0f * glm::vec3(0.0f, side * std::cos(incidence), std::sin(incidence));
  const math::ViewCamera camera = math::lookAtCamera(eye, glm::vec3(0.0f), 0.2f, 1.0f, 0.1f, 20.0f);
  auto frame = renderLinear(surface(material), directions, camera, kSize, kSize);
  EXPECT_TRUE(frame.ok()) << (frame.ok() ? "" : frame.error().message);
  if (!frame.ok()) return {};
  const float* p = frame->image.at(kSize / 2, kSize / 2);
  return {glm::normalize(2.0f * glm::vec3(p[0], p[1], p[2]) - 1.0f), glm::normalize(-eye)};
}

float angleDegrees(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)) / kDegrees;
}

TEST_F(RefractionTest, TransmittedDirectionFollowsSnellsLawFromAir) {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  for (const float ior : {math::ior::kWater, math::ior::kGlass, math::ior::kDiamond}) {
    for (const float incidence : {0.0f, 20.0f, 45.0f, 70.0f}) {
      const Looked looked = lookAt(refractOnly(ior), incidence * kDegrees, 1.0f);
      const auto expected = math::refractDirection(looked.incident, up, 1.0f / ior);
      ASSERT_TRUE(expected.has_value());
      // Snell's law itself, from the angles: sin(i) = n sin(t).
      const float sinT = std::sin(incidence * kDegrees) / ior;
      EXPECT_NEAR(angleDegrees(*expected, -up), std::asin(sinT) / kDegrees, 1e-3f);
      EXPECT_LT(angleDegrees(looked.direction, *expected), 0.5f)
          << "IOR " << ior << " at " << incidence << " degrees";
    }
  }
}

TEST_F(RefractionTest, FromInsideTheDenseMediumBeyondTheCriticalAngleItReflects) {
  const glm::vec3 down(0.0f, -1.0f, 0.0f);  // the normal facing a viewer below the surface
  const float critical = std::asin(1.0f / math::ior::kWater) / kDegrees;  // 48.75 degrees
  ASSERT_NEAR(critical, 48.75f, 0.01f);
  for (const float incidence : {30.0f, 45.0f, 55.0f, 70.0f}) {
    const Looked looked = lookAt(refractOnly(math::ior::kWater), incidence * kDegrees, -1.0f);
    const auto refracted = math::refractDirection(looked.incident, down, math::ior::kWater);
    EXPECT_EQ(refracted.has_value(), incidence < critical);
    const glm::vec3 expected = refracted.value_or(math::reflectDirection(looked.incident, down));
    EXPECT_LT(angleDegrees(looked.direction, expected), 0.5f) << incidence << " degrees from inside water";
  }
}

TEST_F(RefractionTest, FresnelAtNormalIncidenceIsTheSquaredIorRatio) {
  // The reflected hemisphere (towards the viewer) is white, the transmitted one black:
  // a smooth, thin-walled, fully transmissive surface shows exactly its reflectance.
  const CubeRgba32f halves =
      test::cubeFromDirections(64, [](const glm::vec3& d) { return glm::vec3(d.y > 0.0f ? 1.0f : 0.0f); });
  const math::ViewCamera camera = math::lookAtCamera({0, 3, 0}, glm::vec3(0.0f), 0.2f, 1.0f, 0.1f, 20.0f);
  for (const float ior : {math::ior::kWater, math::ior::kGlass, math::ior::kDiamond}) {
    scene::Material glass;
    glass.metallic = 0.0f;
    glass.roughness = 0.0f;
    glass.transmission = 1.0f;
    glass.ior = ior;
    auto frame = renderLinear(surface(glass), halves, camera, kSize, kSize);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    const float expected = std::pow((ior - 1.0f) / (ior + 1.0f), 2.0f);
    EXPECT_NEAR(math::fresnelDielectric(1.0f, 1.0f / ior), expected, 1e-6f);
    EXPECT_NEAR(frame->image.at(kSize / 2, kSize / 2)[1], expected, 1e-3f) << "IOR " << ior;
  }
}

}  // namespace
}  // namespace prism
