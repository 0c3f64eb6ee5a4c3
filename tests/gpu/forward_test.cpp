// The forward pass against CPU references and analytic cases: a mirror sphere matches
// R = 2(N.V)N - V looked up bilinearly on the CPU, the skybox matches the view ray's
// lookup, white spheres in a white furnace match the environment, and the two diffuse
// sources match the cosine-convolved environment.
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "forward_scenes.hpp"
#include "glass_reference.hpp"
#include "gpu_fixture.hpp"
#include "math/optics.hpp"
#include "prism/math/sh9.hpp"
#include "prism/passes/forward.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class ForwardTest : public test::ForwardRenderTest {};

// Smooth, every channel different: a lookup in the wrong direction shows.
glm::vec3 skyRadiance(const glm::vec3& d) {
  return glm::vec3(0.6f + 0.4f * d.x, 0.5f + 0.45f * d.y, 0.55f + 0.3f * d.z + 0.1f * d.x * d.y);
}

scene::Scene oneSphere(const scene::Material& material, uint32_t rings = 64) {
  scene::Scene scene;
  scene.materials.push_back(material);
  scene::MeshBuilder builder(scene);
  builder.sphere(glm::vec3(0.0f), 1.0f, rings, 2 * rings, 0);
  builder.finish("sphere");
  return scene;
}

scene::Material whiteMaterial(float metallic, float roughness) {
  scene::Material m;
  m.baseColor = glm::vec4(1.0f);
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

// Where the ray from the eye first meets the unit sphere at the origin, if it does.
std::optional<glm::vec3> hitUnitSphere(const glm::vec3& eye, const glm::vec3& ray) {
  const float b = glm::dot(eye, ray);
  const float c = glm::dot(eye, eye) - 1.0f;
  const float disc = b * b - c;
  if (disc < 0.0f) return std::nullopt;
  return eye + ray * (-b - std::sqrt(disc));
}

TEST_F(ForwardTest, MirrorSphereMatchesTheCpuReflectionAndTheSkyboxItsViewRays) {
  constexpr uint32_t kSize = 96;
  const CubeRgba32f environment = test::cubeFromDirections(64, skyRadiance, test::Precision::Half);
  const math::ViewCamera camera =
      math::lookAtCamera({0.3f, 0.4f, 3.2f}, glm::vec3(0.0f), 0.75f, 1.0f, 0.1f, 20.0f);
  auto frame = renderLinear(oneSphere(whiteMaterial(1.0f, 0.0f)), environment, camera, kSize, kSize);
  ASSERT_TRUE(frame.ok()) << frame.error().message;

  double sphereSquares = 0.0, skySquares = 0.0, sphereMax = 0.0, skyMax = 0.0;
  uint32_t spherePixels = 0, skyPixels = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
      const float* p = frame->image.at(x, y);
      const glm::vec3 actual(p[0], p[1], p[2]);
      const auto hit = hitUnitSphere(camera.eye, ray);
      if (hit && glm::dot(*hit, -ray) > 0.25f) {  // away from the silhouette, where facets differ
        const glm::vec3 expected = test::sampleCube(environment, math::reflectDirection(ray, *hit));
        const double error = glm::length(actual - expected);
        sphereSquares += error * error;
        sphereMax = std::max(sphereMax, error);
        ++spherePixels;
      } else if (!hit) {
        const double error = glm::length(actual - test::sampleCube(environment, ray));
        skySquares += error * error;
        skyMax = std::max(skyMax, error);
        ++skyPixels;
      }
    }
  }
  ASSERT_GT(spherePixels, 2000u);
  ASSERT_GT(skyPixels, 2000u);
  EXPECT_LT(std::sqrt(sphereSquares / spherePixels), 0.004)
      << "RMS over " << spherePixels << " mirror pixels";
  EXPECT_LT(sphereMax, 0.02);
  EXPECT_LT(std::sqrt(skySquares / skyPixels), 0.002) << "RMS over " << skyPixels << " sky pixels";
  EXPECT_LT(skyMax, 0.01);
}

TEST_F(ForwardTest, PipelinesAreMadeOnFirstUseAndNeverAgain) {
  // Opaque, transmissive and classic materials: three variants, made by the first frame.
  scene::Scene scene;
  scene.materials = {whiteMaterial(1.0f, 0.5f), whiteMaterial(0.0f, 0.0f), whiteMaterial(0.0f, 1.0f)};
  scene.materials[1].transmission = 1.0f;
  scene.materials[2].model = scene::ShadingModel::Classic;
  scene::MeshBuilder builder(scene);
  for (uint32_t i = 0; i < 3; ++i) builder.sphere({float(i) - 1.0f, 0, 0}, 0.4f, 8, 16, i);
  builder.finish("spheres");
  const CubeRgba32f white = test::uniformCube(8, glm::vec3(1.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 0, 4}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);
  const size_t before = renderer().forwardPass().pipelineCount();
  ASSERT_TRUE(renderLinear(scene, white, camera, 16, 16).ok());
  const size_t afterFirst = renderer().forwardPass().pipelineCount();
  ASSERT_TRUE(renderLinear(scene, white, camera, 16, 16).ok());
  EXPECT_LE(afterFirst - before, 3u);
  EXPECT_GE(afterFirst, 3u);
  EXPECT_EQ(renderer().forwardPass().pipelineCount(), afterFirst) << "the second frame made pipelines";
}

TEST_F(ForwardTest, FourTimesMsaaSmoothsTheSilhouetteAndLeavesTheInteriorAlone) {
  constexpr uint32_t kSize = 64;
  const CubeRgba32f environment = test::cubeFromDirections(32, skyRadiance, test::Precision::Half);
  const math::ViewCamera camera =
      math::lookAtCamera({0.0f, 0.0f, 3.0f}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);
  scene::Material black = whiteMaterial(0.0f, 1.0f);
  black.model = scene::ShadingModel::Classic;  // no ambient term: the sphere is exactly black
  black.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f};
  const scene::Scene sphere = oneSphere(black, 32);
  passes::ForwardSettings msaa;
  msaa.samples = passes::ForwardPass::kMsaaSamples;
  auto single = renderLinear(sphere, environment, camera, kSize, kSize);
  auto multi = renderLinear(sphere, environment, camera, kSize, kSize, msaa);
  ASSERT_TRUE(single.ok()) << single.error().message;
  ASSERT_TRUE(multi.ok()) << multi.error().message;
  uint32_t partial = 0, interiorDifferent = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
      const glm::vec3 sky = test::sampleCube(environment, ray);
      const float g = multi->image.at(x, y)[1];
      // How far the ray passes inside (> 0) or outside the sphere; 0.07 is about a pixel here.
      const float b = glm::dot(camera.eye, ray), c = glm::dot(camera.eye, camera.eye) - 1.0f;
      const float margin = b * b - c;                           // > 0: the ray hits
      if (std::abs(margin) < 0.15f) {                           // within about two pixels of the silhouette
        if (g > 0.05f * sky.y && g < 0.95f * sky.y) ++partial;  // between black sphere and sky
      } else if (std::abs(g - single->image.at(x, y)[1]) > 2e-3f) {
        ++interiorDifferent;
      }
    }
  }
  EXPECT_GT(partial, 40u) << "silhouette pixels that mix sphere and sky";
  EXPECT_EQ(interiorDifferent, 0u) << "pixels away from the silhouette that MSAA changed";
}

// Where the ray from `eye` first meets the sphere (centre, radius), if it does.
std::optional<glm::vec3> hitSphere(const glm::vec3& eye, const glm::vec3& ray, const glm::vec3& centre,
                                   float radius) {
  const auto hit = hitUnitSphere((eye - centre) / radius, ray);
  if (!hit) return std::nullopt;
  return centre + radius * *hit;
}

// Compares every pixel whose ray meets the sphere away from its silhouette with
// `expected(hit point, ray)`; returns {RMS, max} of the colour difference and the count.
struct Agreement {
  double rms = 0.0, max = 0.0;
  uint32_t pixels = 0;
};
template <typename Expected>
Agreement compareSphere(const ImageRgba32f& image, const math::ViewCamera& camera, const glm::vec3& centre,
                        float radius, Expected expected) {
  Agreement a;
  double squares = 0.0;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, image.width, image.height);
      const auto hit = hitSphere(camera.eye, ray, centre, radius);
      if (!hit || glm::dot(glm::normalize(*hit - centre), -ray) < 0.3f) continue;
      const float* p = image.at(x, y);
      const double error = glm::length(glm::vec3(p[0], p[1], p[2]) - expected(*hit, ray));
      squares += error * error;
      a.max = std::max(a.max, error);
      ++a.pixels;
    }
  }
  a.rms = std::sqrt(squares / std::max(1u, a.pixels));
  return a;
}

TEST_F(ForwardTest, BoxProjectedMirrorMatchesTheCpuParallaxCorrection) {
  // A mirror sphere away from the probe, in a room-sized box: the lookup is the direction
  // from the probe to where the reflected ray leaves the box.
  const glm::vec3 centre(1.2f, -0.4f, 0.3f), probe(0.0f), boxMin(-3.0f), boxMax(3.0f, 2.0f, 3.0f);
  scene::Scene scene;
  scene.materials.push_back(whiteMaterial(1.0f, 0.0f));
  scene::MeshBuilder builder(scene);
  builder.sphere(centre, 0.6f, 48, 96, 0);
  builder.finish("sphere");
  const CubeRgba32f environment = test::cubeFromDirections(64, skyRadiance, test::Precision::Half);
  const math::ViewCamera camera = math::lookAtCamera({1.0f, 0.2f, 2.6f}, centre, 0.7f, 1.0f, 0.1f, 20.0f);
  passes::ForwardSettings settings;
  settings.boxProjection = true;
  settings.boxMin = boxMin;
  settings.boxMax = boxMax;
  settings.probe = probe;
  auto frame = renderLinear(scene, environment, camera, 80, 80, settings);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const Agreement agreement =
      compareSphere(frame->image, camera, centre, 0.6f, [&](const glm::vec3& p, const glm::vec3& ray) {
        const glm::vec3 r = math::reflectDirection(ray, glm::normalize(p - centre));
        const glm::vec3 far = glm::max((boxMax - p) / r, (boxMin - p) / r);
        const float t = std::min({far.x, far.y, far.z});
        return test::sampleCube(environment, p + t * r - probe);
      });
  ASSERT_GT(agreement.pixels, 1500u);
  EXPECT_LT(agreement.rms, 0.004);
  EXPECT_LT(agreement.max, 0.02);
}

TEST_F(ForwardTest, SolidDispersiveGlassSphereMatchesTheCpuInternalBounceReference) {
  // Fresnel-weighted reflection plus, per channel, the ray refracted in at its own IOR,
  // through the sphere (absorbed on the way), out through the exit's Fresnel, and the
  // light reflected inside that leaves later: exact for a sphere whose thickness is its
  // diameter.
  scene::Material glass = whiteMaterial(0.0f, 0.0f);
  glass.transmission = 1.0f;
  glass.ior = 1.5f;
  glass.dispersion = 3.0f;
  glass.thickness = 2.0f;
  glass.attenuationColor = {0.8f, 0.9f, 0.6f};
  glass.attenuationDistance = 1.5f;
  auto encoded = [](const glm::vec3& d) { return 0.5f + 0.5f * d; };  // every direction its own colour
  const CubeRgba32f environment = test::cubeFromDirections(64, encoded, test::Precision::Half);
  const math::ViewCamera camera =
      math::lookAtCamera({0.4f, 0.5f, 3.0f}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);
  auto frame = renderLinear(oneSphere(glass), environment, camera, 72, 72);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const test::SolidGlass reference{.ior = glass.ior,
                                    .dispersion = glass.dispersion,
                                    .sigma = -glm::log(glass.attenuationColor) / glass.attenuationDistance};
  const Agreement agreement = compareSphere(
      frame->image, camera, glm::vec3(0.0f), 1.0f, [&](const glm::vec3& p, const glm::vec3& ray) {
        return test::solidSphereRadiance(p, ray, glm::vec3(0.0f), 1.0f, reference,
                                         [&](const glm::vec3& d) { return test::sampleCube(environment, d); });
      });
  ASSERT_GT(agreement.pixels, 1000u);
  // Measured 0.00022; the two-interface model (every exit transmits all) is 0.017 off.
  EXPECT_LT(agreement.rms, 0.002);
  EXPECT_LT(agreement.max, 0.015);
}

TEST_F(ForwardTest, EmissiveAddsAndOcclusionScalesTheProbeLight) {
  // A rough white dielectric quad in a white furnace reflects 1; an occlusion texel of
  // 0.25 at strength 0.8 scales that to 1 + 0.8 (0.25 - 1) = 0.4, and emissive adds on top.
  scene::Scene scene;
  scene::Material m = whiteMaterial(0.0f, 1.0f);
  m.emissive = {0.5f, 0.25f, 0.125f};
  m.occlusionStrength = 0.8f;
  m.occlusionTexture.texture = 0;
  scene.images.push_back(ImageRgba32f::filled(1, 1, 0.25f, 0.25f, 0.25f, 1.0f));
  scene.textures.push_back(scene::Texture{0});
  scene.materials.push_back(m);
  scene::MeshBuilder builder(scene);
  builder.quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0}, 0);  // facing +Z, the camera
  builder.finish("panel");
  const CubeRgba32f white = test::uniformCube(16, glm::vec3(1.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 0, 3}, glm::vec3(0.0f), 0.5f, 1.0f, 0.1f, 20.0f);
  auto frame = renderLinear(scene, white, camera, 17, 17);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const float* p = frame->image.at(8, 8);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], 0.4f + m.emissive[c], 3e-3f) << "channel " << c;
}

TEST_F(ForwardTest, PointAndSpotLightsFallOffAsTheInverseSquareAndTheCone) {
  // Classic diffuse only: I = kD base max(N.L, 0) intensity attenuation.
  scene::Scene scene;
  scene::Material material;
  material.model = scene::ShadingModel::Classic;
  material.baseColor = glm::vec4(1.0f);
  material.classic = {.ambient = 0.0f, .diffuse = 1.0f, .specular = 0.0f};
  scene.materials.push_back(material);
  scene::MeshBuilder builder(scene);
  builder.quad({-4, 0, 4}, {8, 0, 0}, {0, 0, -8}, 0);
  builder.finish("floor");
  const CubeRgba32f black = test::uniformCube(16, glm::vec3(0.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 5, 0.01f}, glm::vec3(0.0f), 1.2f, 1.0f, 0.1f, 20.0f);
  constexpr uint32_t kSize = 33;
  auto floorPoint = [&](uint32_t x, uint32_t y) {  // where pixel (x, y) sees the floor
    const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
    return camera.eye + ray * (-camera.eye.y / ray.y);
  };

  scene::Light point;
  point.type = scene::LightType::Point;
  point.position = {0.0f, 2.0f, 0.0f};
  point.intensity = 8.0f;
  scene.lights = {point};
  auto frame = renderLinear(scene, black, camera, kSize, kSize);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  for (const auto& [x, y] : {std::pair{16u, 16u}, std::pair{4u, 20u}, std::pair{28u, 9u}}) {
    const glm::vec3 offset = point.position - floorPoint(x, y);
    const float expected = point.intensity * (offset.y / glm::length(offset)) / glm::dot(offset, offset);
    EXPECT_NEAR(frame->image.at(x, y)[0], expected, 2e-3f * expected + 1e-4f)
        << "point light at pixel " << x << "," << y;
  }

  scene::Light spot = point;
  spot.type = scene::LightType::Spot;
  spot.direction = {0.0f, -1.0f, 0.0f};
  spot.innerConeAngle = 0.3f;
  spot.outerConeAngle = 0.6f;
  scene.lights = {spot};
  frame = renderLinear(scene, black, camera, kSize, kSize);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const float inside = frame->image.at(16, 16)[0];
  EXPECT_NEAR(inside, spot.intensity / 4.0f, 2e-3f) << "on the axis, inside the inner cone";
  for (uint32_t x = 0; x < kSize; ++x) {
    const glm::vec3 offset = spot.position - floorPoint(x, 16);
    const float angle = std::acos(offset.y / glm::length(offset));
    const float value = frame->image.at(x, 16)[0];
    if (angle > spot.outerConeAngle + 0.02f) {
      EXPECT_EQ(value, 0.0f) << "outside the outer cone at x " << x;
    }
    if (angle < spot.innerConeAngle - 0.02f) {
      const float expected = spot.intensity * (offset.y / glm::length(offset)) / glm::dot(offset, offset);
      EXPECT_NEAR(value, expected, 2e-3f * expected + 1e-4f) << "inside the inner cone at x " << x;
    }
  }
}

// Mean radiance of the pixels within 70% of the sphere's image radius.
struct SphereStats {
  double mean = 0.0, max = 0.0;
};
SphereStats sphereStats(const ImageRgba32f& image, const math::ViewCamera& camera, const glm::vec3& centre,
                        float radius) {
  const glm::vec2 c = test::projectToPixel(camera, centre, image.width, image.height);
  const glm::vec2 edge =
      test::projectToPixel(camera, centre + glm::vec3(radius, 0, 0), image.width, image.height);
  const float r = 0.7f * glm::length(edge - c);
  SphereStats stats;
  uint32_t count = 0;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      if (glm::length(glm::vec2(x + 0.5f, y + 0.5f) - c) > r) continue;
      for (int ch = 0; ch < 3; ++ch) {
        stats.mean += image.at(x, y)[ch];
        stats.max = std::max(stats.max, double(image.at(x, y)[ch]));
      }
      ++count;
    }
  }
  stats.mean /= 3.0 * std::max(1u, count);
  return stats;
}

TEST_F(ForwardTest, WhiteFurnaceSpheresMatchTheEnvironment) {
  // Rows: metals, dielectrics, solid transmissive dielectrics; roughness 0 .. 1 left to right.
  scene::Scene scene;
  scene::MeshBuilder builder(scene);
  std::vector<std::pair<glm::vec3, bool>> spheres;  // centre, metal
  for (int row = 0; row < 3; ++row) {
    for (int i = 0; i < 5; ++i) {
      scene::Material material = whiteMaterial(row == 0 ? 1.0f : 0.0f, float(i) / 4.0f);
      if (row == 2) {
        material.transmission = 1.0f;
        material.thickness = 1.0f;
      }
      scene.materials.push_back(material);
      const glm::vec3 centre((float(i) - 2.0f) * 1.1f, 1.1f - 1.1f * float(row), 0.0f);
      builder.sphere(centre, 0.5f, 24, 48, uint32_t(scene.materials.size() - 1));
      spheres.push_back({centre, row == 0});
    }
  }
  builder.finish("spheres");
  const CubeRgba32f white = test::uniformCube(32, glm::vec3(1.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 0, 8}, glm::vec3(0.0f), 0.6f, 1.6f, 0.1f, 20.0f);
  for (const bool multiScatter : {true, false}) {
    passes::ForwardSettings settings;
    settings.multiScatter = multiScatter;
    auto frame = renderLinear(scene, white, camera, 192, 120, settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    for (size_t s = 0; s < spheres.size(); ++s) {
      const SphereStats stats = sphereStats(frame->image, camera, spheres[s].first, 0.5f);
      const char* kinds[] = {"metal", "dielectric", "transmissive dielectric"};
      const std::string what = std::string(kinds[s / 5]) + " at roughness " +
                               std::to_string(float(s % 5) / 4.0f) +
                               (multiScatter ? "" : " (single scattering)");
      EXPECT_LE(stats.max, 1.003) << what;  // no brighter than the furnace (half precision)
      if (multiScatter && spheres[s].second) {
        EXPECT_NEAR(stats.mean, 1.0, 0.03) << what;
      }
      if (!multiScatter && spheres[s].second && s % 5 == 4) {
        EXPECT_LT(stats.mean, 0.9) << what << " loses energy";
      }
    }
  }
}

// The sphere test views: the unit sphere from above and in front, 48 x 48, every third
// pixel that sees it well (not grazing) compared with `expected` at its hit point.
struct SphereView {
  static constexpr uint32_t kSize = 48;
  math::ViewCamera camera = math::lookAtCamera({0.0f, 1.5f, 2.8f}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);

  // The worst error over those pixels (relative to the expected value, or absolute).
  template <typename Expected>
  double worst(const ImageRgba32f& image, Expected&& expected, bool relative, uint32_t& checked) const {
    double worst = 0.0;
    for (uint32_t y = 0; y < kSize; y += 3) {
      for (uint32_t x = 0; x < kSize; x += 3) {
        const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
        const auto hit = hitUnitSphere(camera.eye, ray);
        if (!hit || glm::dot(*hit, -ray) < 0.3f) continue;
        const glm::dvec3 want = expected(*hit);
        const float* p = image.at(x, y);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - want[c]) / (relative ? want[c] : 1.0));
        ++checked;
      }
    }
    return worst;
  }
};

TEST_F(ForwardTest, DiffuseSourcesMatchTheCosineConvolvedEnvironment) {
  // The classic model with only its ambient term: I = base E(n) / pi.
  scene::Material material;
  material.model = scene::ShadingModel::Classic;
  material.classic = {.ambient = 1.0f, .diffuse = 0.0f, .specular = 0.0f};
  const CubeRgba32f environment = test::cubeFromDirections(32, skyRadiance, test::Precision::Half);
  const SphereView view;
  for (const auto source : {passes::DiffuseSource::Sh9, passes::DiffuseSource::IrradianceCube}) {
    passes::ForwardSettings settings;
    settings.diffuse = source;
    auto frame = renderLinear(oneSphere(material, 32), environment, view.camera, view.kSize, view.kSize, settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    uint32_t checked = 0;
    const double worst = view.worst(
        frame->image,
        [&](const glm::vec3& n) { return math::cosineIrradiance(environment, glm::dvec3(n)) / 3.14159265358979; },
        true, checked);
    ASSERT_GT(checked, 50u);
    // SH9 is exact for this smooth, low-order sky up to its band-3 residue.
    EXPECT_LT(worst, 0.01) << (source == passes::DiffuseSource::Sh9 ? "SH9" : "irradiance cube");
  }
}

// The debug views replace the shading of any material (a gold metal here, which
// reflects and diffuses nothing like them): the normals view shows the unit sphere's
// normal n / 2 + 1/2 (the hit point itself), the diffuse-light view E(n) / pi.
TEST_F(ForwardTest, DebugViewsShowTheNormalAndTheDiffuseLight) {
  scene::Material gold = whiteMaterial(1.0f, 0.3f);
  gold.baseColor = {1.0f, 0.78f, 0.34f, 1.0f};
  const CubeRgba32f environment = test::cubeFromDirections(32, skyRadiance, test::Precision::Half);
  const SphereView sphere;
  for (const auto view : {passes::ForwardDebugView::Normals, passes::ForwardDebugView::DiffuseLight}) {
    passes::ForwardSettings settings;
    settings.debugView = view;
    auto frame = renderLinear(oneSphere(gold, 32), environment, sphere.camera, sphere.kSize, sphere.kSize, settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    uint32_t checked = 0;
    const double worst = sphere.worst(
        frame->image,
        [&](const glm::vec3& n) {
          return view == passes::ForwardDebugView::Normals
                     ? glm::dvec3(n) * 0.5 + 0.5
                     : math::cosineIrradiance(environment, glm::dvec3(n)) / 3.14159265358979;
        },
        false, checked);
    ASSERT_GT(checked, 50u);
    // The mesh's interpolated normals are within a few thousandths of the sphere's.
    EXPECT_LT(worst, 0.02) << (view == passes::ForwardDebugView::Normals ? "normals" : "diffuse light");
  }
}

TEST_F(ForwardTest, DirectionalLightGivesLambertOnTheClassicDiffuseTerm) {
  scene::Scene scene;
  scene::Material material;
  material.model = scene::ShadingModel::Classic;
  material.baseColor = glm::vec4(0.5f, 0.25f, 1.0f, 1.0f);
  material.classic = {.ambient = 0.0f, .diffuse = 1.0f, .specular = 0.0f};
  scene.materials.push_back(material);
  scene::MeshBuilder builder(scene);
  builder.quad({-2, 0, 2}, {4, 0, 0}, {0, 0, -4}, 0);  // facing +Y
  builder.finish("floor");
  scene::Light sun;
  sun.type = scene::LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(1.0f, -2.0f, 0.5f));
  sun.intensity = 3.0f;
  scene.lights.push_back(sun);
  const CubeRgba32f black = test::uniformCube(16, glm::vec3(0.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 3, 0.01f}, glm::vec3(0.0f), 0.5f, 1.0f, 0.1f, 20.0f);
  auto frame = renderLinear(scene, black, camera, 17, 17);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const float cosine = -sun.direction.y;
  const float* p = frame->image.at(8, 8);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(p[c], material.baseColor[c] * 3.0f * cosine, 2e-3f) << "channel " << c;
}

// Issue 29: the punctual lights' specular had no analytic test (a Schlick exponent of 4
// instead of 5 failed only three goldens at the margin). A rough metal floor under a
// directional and a point light, black sky, multi-scatter off: each pixel against the
// closed form D(n.h) V(n.v, n.l) F(v.h) (n.l) E, written out here: GGX, Smith-GGX
// height-correlated visibility, Schlick's Fresnel. The red channel's f0 is low, so its
// value is mostly Fresnel; the camera looks along the floor so that v.h runs low. The
// bound, 1e-4, is 3x the worst error the shader measures (3.3e-5).
TEST_F(ForwardTest, PunctualSpecularMatchesClosedFormGgxAndSchlick) {
  constexpr float kRoughness = 0.5f, kAlpha = kRoughness * kRoughness;
  const glm::vec3 f0(0.04f, 0.5f, 0.9f);
  scene::Scene scene;
  scene::Material metal;
  metal.baseColor = glm::vec4(f0, 1.0f);
  metal.metallic = 1.0f;
  metal.roughness = kRoughness;
  scene.materials.push_back(metal);
  scene::MeshBuilder builder(scene);
  builder.quad({-6, 0, 6}, {12, 0, 0}, {0, 0, -12}, 0);
  builder.finish("floor");
  const CubeRgba32f black = test::uniformCube(16, glm::vec3(0.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 1.0f, 4.0f}, {0, 0, -2.0f}, 1.0f, 1.0f, 0.1f, 30.0f);
  constexpr uint32_t kSize = 48;
  passes::ForwardSettings settings;
  settings.multiScatter = false;
  const auto closedForm = [&](const glm::vec3& p, const glm::vec3& l, float irradiance, int c) {
    const glm::vec3 n(0, 1, 0), v = glm::normalize(camera.eye - p), h = glm::normalize(l + v);
    const double noh = glm::dot(n, h), nov = glm::dot(n, v), nol = glm::dot(n, l), voh = glm::dot(v, h);
    const double a2 = double(kAlpha) * kAlpha;
    const double d = a2 / (3.14159265358979 * std::pow(noh * noh * (a2 - 1.0) + 1.0, 2.0));
    const double vis =
        0.5 / (nol * std::sqrt(nov * nov * (1.0 - a2) + a2) + nov * std::sqrt(nol * nol * (1.0 - a2) + a2));
    const double fresnel = f0[c] + (1.0 - f0[c]) * std::pow(1.0 - voh, 5.0);
    return d * vis * fresnel * nol * irradiance;
  };
  const auto floorPoint = [&](uint32_t x, uint32_t y) {
    const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
    return camera.eye + ray * (-camera.eye.y / ray.y);
  };
  scene::Light sun = test::directionalLight({0.0f, -0.35f, 1.0f}, 2.0f);  // low, facing the camera
  scene::Light point;
  point.type = scene::LightType::Point;
  point.position = {0.0f, 0.6f, -4.0f};
  point.intensity = 3.0f;
  double worst = 0.0;
  for (const scene::Light& light : {sun, point}) {
    scene.lights = {light};
    auto frame = renderLinear(scene, black, camera, kSize, kSize, settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    uint32_t compared = 0;
    for (uint32_t y = kSize / 2 + 2; y < kSize; y += 3) {
      for (uint32_t x = 2; x < kSize; x += 5) {
        const glm::vec3 p = floorPoint(x, y);
        const bool directional = light.type == scene::LightType::Directional;
        const glm::vec3 toLight = directional ? -light.direction : light.position - p;
        const glm::vec3 l = glm::normalize(toLight);
        const float irradiance = directional ? light.intensity : light.intensity / glm::dot(toLight, toLight);
        for (int c = 0; c < 3; ++c) {
          const double expected = closedForm(p, l, irradiance, c);
          if (expected < 1e-3) continue;
          const double relative = std::abs(frame->image.at(x, y)[c] - expected) / expected;
          worst = std::max(worst, relative);
          EXPECT_LT(relative, 1e-4) << (directional ? "directional" : "point") << " light, pixel " << x << ","
                                    << y << " channel " << c << ": " << frame->image.at(x, y)[c] << " vs "
                                    << expected;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 100u);
  }
  std::printf("punctual GGX + Schlick: worst relative error %.2e\n", worst);
}

}  // namespace
}  // namespace prism

namespace prism::passes {
namespace {

// ForwardPass::add makes the pipelines its draws lack; prewarm makes them all first, so the
// first frame makes none.
class ForwardPrewarm : public test::GpuTest {
 protected:
  // One frame of `view` declared in `graph`, lit by a probe no pass writes (the frame is
  // declared, not compiled to run).
  static void addFrame(graph::FrameGraph& graph, const ForwardPass& pass, const SceneView& view) {
    using graph::TextureDesc;
    ProbeLighting lighting;
    lighting.specular = graph.create("specular", TextureDesc::cube(graph::kRadianceFormat, 8, 4));
    lighting.irradiance = graph.create("irradiance", TextureDesc::cube(graph::kRadianceFormat, 4));
    lighting.sh = graph.create("sh", graph::BufferDesc{144});
    lighting.brdfLut = graph.create("lut", TextureDesc::image2D(VK_FORMAT_R16G16_SFLOAT, 8, 8));
    ForwardSettings settings;
    settings.camera = math::lookAtCamera({0, 0, 4}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);
    pass.add(graph, view, lighting, settings, 16, 16);
  }

  // The pipelines one frame's add() creates on `pass`.
  size_t pipelinesMadeByAFrame(const ForwardPass& pass, const SceneView& view) {
    graph::FrameGraph graph;
    const size_t before = pass.pipelineCount();
    addFrame(graph, pass, view);
    return pass.pipelineCount() - before;
  }
};

TEST_F(ForwardPrewarm, LeavesTheFirstFrameNoPipelineToMake) {
  scene::Scene scene;
  for (int i = 0; i < 4; ++i) scene.materials.push_back(Material{});
  scene.materials[1].transmission = 1.0f;
  scene.materials[2].model = ShadingModel::Classic;
  scene.materials[3].alphaMode = AlphaMode::Mask;
  scene::MeshBuilder builder(scene);
  for (uint32_t i = 0; i < 4; ++i) builder.sphere({float(i) - 1.5f, 0, 0}, 0.4f, 8, 16, i);
  builder.finish("spheres");
  auto gpu = scene::GpuScene::upload(context(), scene);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  const SceneView view = gpu->view();

  auto cold = ForwardPass::create(context());
  ASSERT_TRUE(cold.ok()) << cold.error().message;
  EXPECT_EQ(pipelinesMadeByAFrame(*cold, view), 4u) << "without prewarm the first frame makes them";

  auto warm = ForwardPass::create(context());
  ASSERT_TRUE(warm.ok()) << warm.error().message;
  ASSERT_TRUE(warm->prewarm(view).ok());
  EXPECT_EQ(warm->pipelineCount(), 4u);
  EXPECT_EQ(pipelinesMadeByAFrame(*warm, view), 0u);
  ForwardSettings twoSamples;
  twoSamples.samples = 2;
  EXPECT_FALSE(warm->prewarm(view, twoSamples).ok()) << "2 samples is not a variant";
}

// Issue 30: a view with room for one transform and four draws drew with no error. Each
// buffer too small for what the draws read is a compile error naming it.
TEST_F(ForwardPrewarm, ASceneViewTooSmallForItsDrawsIsACompileErrorNamingTheBuffer) {
  scene::Scene scene;
  scene.materials.assign(4, Material{});  // one draw each
  scene::MeshBuilder builder(scene);
  for (uint32_t i = 0; i < 4; ++i) builder.sphere({float(i) - 1.5f, 0, 0}, 0.4f, 8, 16, i);
  builder.finish("spheres");
  auto gpu = scene::GpuScene::upload(context(), scene);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  auto pass = ForwardPass::create(context());
  ASSERT_TRUE(pass.ok()) << pass.error().message;
  ASSERT_EQ(gpu->view().draws.size(), 4u);
  const auto failure = [&](const SceneView& view) {
    graph::FrameGraph graph;
    addFrame(graph, *pass, view);
    graph::GraphResources resources(context());
    const Status status = graph.compile(resources);
    return status.ok() ? std::string() : status.error().message;
  };
  SceneView view = gpu->view();
  view.drawTransforms.size = sizeof(GpuDrawTransform);  // room for one of the four
  EXPECT_NE(failure(view).find("SceneView::drawTransforms holds 128 bytes; the draws read 512"),
            std::string::npos)
      << failure(view);
  view = gpu->view();
  view.indices.size = 12;
  EXPECT_NE(failure(view).find("SceneView::indices holds 12 bytes"), std::string::npos) << failure(view);
  view = gpu->view();
  view.materialInfo = {};
  EXPECT_NE(failure(view).find("SceneView::materialInfo has 0 entries; the draws use 4 materials"),
            std::string::npos)
      << failure(view);
  EXPECT_EQ(failure(gpu->view()).find("SceneView::"), std::string::npos) << "the whole view fits";
}

}  // namespace
}  // namespace prism::passes
