// Solid glass as a user renders it: a glTF UV sphere (KHR_materials_transmission, _ior,
// _volume) through the loader and prism-render, against a CPU ray trace of the sphere.
// Under an environment that stores each direction d as its colour (0.5 + 0.5 d) every
// pixel spells out the direction it looked up.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <optional>

#include "forward_scenes.hpp"
#include "glass_reference.hpp"
#include "gltf_writer.hpp"
#include "image_diff.hpp"
#include "math/environment_mapping.hpp"
#include "math/optics.hpp"
#include "prism/image.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;
constexpr float kDegrees = 3.14159265f / 180.0f;
constexpr uint32_t kSize = 256;
const glm::vec3 kEye(0.0f, 0.0f, -4.0f);
constexpr float kFovDegrees = 40.0f;

fs::path outputDir() {
  const fs::path dir = fs::path(test::testOutputDir()) / "glass_sphere_tool";
  fs::create_directories(dir);
  return dir;
}

// A float equirect NAME.exr whose every pixel holds radiance(its direction).
template <typename Radiance>
fs::path writeSky(const std::string& name, Radiance radiance, uint32_t width = 2048) {
  const fs::path path = outputDir() / (name + ".exr");
  ImageRgba32f sky = ImageRgba32f::filled(width, width / 2, 0, 0, 0, 1);
  for (uint32_t y = 0; y < sky.height; ++y) {
    for (uint32_t x = 0; x < sky.width; ++x) {
      const glm::vec3 value =
          radiance(math::directionFromEquirect({(x + 0.5f) / sky.width, (y + 0.5f) / sky.height}));
      for (int c = 0; c < 3; ++c) sky.at(x, y)[c] = value[c];
    }
  }
  EXPECT_TRUE(writeExr(path, sky, ExrPixelType::Float).ok());
  return path;
}

glm::vec3 encodedDirection(const glm::vec3& d) { return 0.5f + 0.5f * d; }
fs::path directionCodedSky() { return writeSky("directions", encodedDirection); }

// prism-render's image of `gltf` from kEye looking at the origin, linear radiance.
std::optional<ImageRgba32f> renderSphere(const fs::path& gltf, const fs::path& sky, const std::string& more = "") {
  const fs::path out = fs::path(gltf).replace_extension(".exr");
  fs::remove(out);
  const test::ToolRun run = test::runTool(
      PRISM_RENDER_PATH, "--scene " + gltf.string() + " --env " + sky.string() +
                             " --look-from 0,0,-4 --look-at 0,0,0 --fov 40 --size 256x256 --tonemap none --validation" + more +
                             " --out " + out.string());
  EXPECT_EQ(run.exitCode, 0) << run.output;
  auto image = loadImage(out);
  if (!image.ok()) {
    ADD_FAILURE() << image.error().message;
    return std::nullopt;
  }
  return std::move(*image);
}

// prism-render's camera for renderSphere's arguments.
math::ViewCamera sphereCamera() {
  return math::lookAtCamera(kEye, glm::vec3(0.0f), kFovDegrees * kDegrees, 1.0f, 4e-3f, 400.0f);
}

float angleDegrees(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)) / kDegrees;
}

// Where the view ray `ray` from kEye leaves a unit sphere at the origin after refracting
// in and out at `ior`; nullopt when it misses.
std::optional<glm::vec3> traceSphere(const glm::vec3& ray, float ior) {
  const float b = glm::dot(kEye, ray), c = glm::dot(kEye, kEye) - 1.0f;
  if (b * b - c <= 0.0f) return std::nullopt;
  const glm::vec3 hit = kEye + (-b - std::sqrt(b * b - c)) * ray;
  const glm::vec3 inside = *math::refractDirection(ray, hit, 1.0f / ior);
  const glm::vec3 exitPoint = hit + inside * (2.0f * glm::dot(inside, -hit));
  return math::refractDirection(inside, -exitPoint, ior);  // inside a sphere the exit never reflects totally
}

struct Deviation {
  float worst = 0.0f, worstImpact = 0.0f;
  uint32_t pixels = 0;
};

// The largest angle between each pixel's looked-up direction and the ray trace's, over the
// pixels whose ray passes the centre at up to `maxImpact` radii.
Deviation exitDeviation(const ImageRgba32f& image, float ior, float maxImpact) {
  const math::ViewCamera camera = sphereCamera();
  Deviation d;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, image.width, image.height);
      const float impact = glm::length(glm::cross(-kEye, ray));
      if (impact > maxImpact) continue;
      const auto expected = traceSphere(ray, ior);
      if (!expected) continue;
      const float* p = image.at(x, y);
      const float angle = angleDegrees(2.0f * glm::vec3(p[0], p[1], p[2]) - 1.0f, *expected);
      if (angle > d.worst) {
        d.worst = angle;
        d.worstImpact = impact;
      }
      ++d.pixels;
    }
  }
  return d;
}

// KHR_materials_specular's factor 0 takes the reflections out: the pixel is the refracted
// ray's alone.
std::string glassMaterial(float ior, const std::string& more = "") {
  return R"({"pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0},
  "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                 "KHR_materials_ior": {"ior": )" +
         std::to_string(ior) + R"(}, "KHR_materials_volume": {"thicknessFactor": 2},
                 "KHR_materials_specular": {"specularFactor": 0})" +
         more + "}}";
}

TEST(GlassSphereTool, ExitDirectionsMatchTheTwoInterfaceRayTrace) {
  // Before float radiance, half-float rounding in the environment, the cube and the
  // output put pixels up to 0.17 degrees off (and reading the direction from an image
  // that mixes in the Fresnel reflection, as the issue did, showed a lens of IOR ~1.43).
  const fs::path gltf = outputDir() / "glass.gltf";
  ASSERT_TRUE(test::writeSphereGltf(gltf, {.materialJson = glassMaterial(1.5f)}));
  const auto image = renderSphere(gltf, directionCodedSky());
  ASSERT_TRUE(image);
  const Deviation d = exitDeviation(*image, 1.5f, 0.9f);
  EXPECT_GT(d.pixels, 20000u);
  EXPECT_LT(d.worst, 0.1f) << "at " << d.worstImpact << " of the radius";
}

TEST(GlassSphereTool, DispersiveExitDirectionsMatchTheRayTracePerChannel) {
  // KHR_materials_dispersion: each channel refracts at its own IOR, so channel c holds
  // 0.5 + 0.5 d_c[c] of its own exit direction d_c.
  const fs::path gltf = outputDir() / "dispersive.gltf";
  ASSERT_TRUE(test::writeSphereGltf(
      gltf, {.materialJson = glassMaterial(1.5f, R"(, "KHR_materials_dispersion": {"dispersion": 3})")}));
  const auto image = renderSphere(gltf, directionCodedSky());
  ASSERT_TRUE(image);
  const glm::vec3 iors = math::dispersionIors(1.5f, 3.0f);
  const math::ViewCamera camera = sphereCamera();
  float worst = 0.0f;
  uint32_t pixels = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
      if (glm::length(glm::cross(-kEye, ray)) > 0.9f) continue;
      for (int c = 0; c < 3; ++c) {
        const auto expected = traceSphere(ray, iors[c]);
        if (!expected) continue;
        // A component's error in radians bounds its share of the angle.
        worst = std::max(worst, std::abs(2.0f * image->at(x, y)[c] - 1.0f - (*expected)[c]) / kDegrees);
      }
      ++pixels;
    }
  }
  EXPECT_GT(pixels, 20000u);
  EXPECT_LT(worst, 0.1f) << "degrees";
}

// Bright toward +Y+Z, dark the other way: the through, reflected and internally bounced
// directions all see different radiance.
glm::vec3 twoToneRadiance(const glm::vec3& d) {
  return glm::vec3(1.0f + 0.9f * glm::dot(d, glm::normalize(glm::vec3(0.0f, 1.0f, 1.0f))));
}

TEST(GlassSphereTool, EnergyMatchesTheInternalBounceReferenceAndTheFurnaceStaysWhite) {
  // The exit's Fresnel and the light reflected inside that leaves later. The two-interface
  // model (every exit transmits all) is 4% too bright at the centre and 9% at 0.9 radii.
  const fs::path gltf = outputDir() / "clear_glass.gltf";
  ASSERT_TRUE(test::writeSphereGltf(gltf, {.materialJson = R"({"pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0},
  "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}, "KHR_materials_ior": {"ior": 1.5},
                 "KHR_materials_volume": {"thicknessFactor": 2}}})"}));
  const auto lit = renderSphere(gltf, writeSky("two_tone", twoToneRadiance));
  const auto furnace = renderSphere(gltf, writeSky("white", [](const glm::vec3&) { return glm::vec3(1.0f); }));
  ASSERT_TRUE(lit && furnace);
  const math::ViewCamera camera = sphereCamera();
  float worst = 0.0f, worstImpact = 0.0f, furnaceWorst = 0.0f;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
      const float impact = glm::length(glm::cross(-kEye, ray));
      if (impact > 0.9f) continue;
      const float b = glm::dot(kEye, ray);
      const glm::vec3 hit = kEye + (-b - std::sqrt(b * b - glm::dot(kEye, kEye) + 1.0f)) * ray;
      const float expected = test::solidSphereRadiance(hit, ray, glm::vec3(0.0f), 1.0f, {}, twoToneRadiance).g;
      const float error = std::abs(lit->at(x, y)[1] / expected - 1.0f);
      if (error > worst) {
        worst = error;
        worstImpact = impact;
      }
      furnaceWorst = std::max(furnaceWorst, std::abs(furnace->at(x, y)[1] - 1.0f));
    }
  }
  std::printf("worst relative error %.4f at %.2f radii; white furnace off by %.2g\n", worst, worstImpact,
              furnaceWorst);
  EXPECT_LT(worst, 0.01f) << "relative, at " << worstImpact << " radii";
  EXPECT_LT(furnaceWorst, 1e-3f);
}

// The largest relative difference between two renders over the pixels of the sphere.
float sphereDifference(const ImageRgba32f& a, const ImageRgba32f& b) {
  const math::ViewCamera camera = sphereCamera();
  float worst = 0.0f;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      if (glm::length(glm::cross(-kEye, test::pixelRay(camera, x, y, kSize, kSize))) > 0.95f) continue;
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(a.at(x, y)[c] - b.at(x, y)[c]) / std::max(b.at(x, y)[c], 1e-3f));
      }
    }
  }
  return worst;
}

// A glTF sphere with `material` (and, with `texture`, a 4 x 4 PNG of that colour as
// image 0 / texture 0 beside it), rendered under `sky`.
std::optional<ImageRgba32f> renderMaterial(const std::string& name, const std::string& material, const fs::path& sky,
                                           const std::optional<glm::vec3>& texture = std::nullopt) {
  const fs::path gltf = outputDir() / (name + ".gltf");
  test::GltfSphere sphere{.materialJson = material};
  if (texture) {
    const fs::path png = outputDir() / (name + ".png");
    EXPECT_TRUE(writePng(png, ImageRgba32f::filled(4, 4, srgbToLinear(texture->x), srgbToLinear(texture->y),
                                                   srgbToLinear(texture->z)))
                    .ok());
    sphere.moreJson = R"("images": [{"uri": ")" + png.filename().string() + R"("}], "textures": [{"source": 0}])";
  }
  EXPECT_TRUE(test::writeSphereGltf(gltf, sphere));
  return renderSphere(gltf, sky, " --cube-size 64");
}

std::string transmissive(const std::string& transmission, const std::string& volume, float roughness = 0.0f,
                         float ior = 1.5f, const std::string& more = "") {
  return R"({"pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": )" + std::to_string(roughness) +
         R"(}, "extensions": {"KHR_materials_transmission": {)" + transmission +
         R"(}, "KHR_materials_ior": {"ior": )" + std::to_string(ior) + "}" +
         (volume.empty() ? "" : R"(, "KHR_materials_volume": {)" + volume + "}") + more + "}}";
}

// 128 / 255: what a PNG byte of 128 reads as (transmission and thickness maps are data).
constexpr float kHalfByte = 128.0f / 255.0f;

TEST(GlassSphereTool, TransmissionTextureScalesTheTransmissionFactor) {
  // Its red channel multiplies transmissionFactor (before, the texture was ignored).
  const fs::path sky = writeSky("two_tone_small", twoToneRadiance, 512);
  const auto textured = renderMaterial("transmission_map", transmissive(R"("transmissionFactor": 1,
      "transmissionTexture": {"index": 0})", R"("thicknessFactor": 2)"), sky, glm::vec3(kHalfByte, 1.0f, 1.0f));
  const auto factor = renderMaterial(
      "transmission_half", transmissive(R"("transmissionFactor": )" + std::to_string(kHalfByte), R"("thicknessFactor": 2)"), sky);
  const auto full = renderMaterial("transmission_full", transmissive(R"("transmissionFactor": 1)", R"("thicknessFactor": 2)"), sky);
  ASSERT_TRUE(textured && factor && full);
  EXPECT_LT(sphereDifference(*textured, *factor), 1e-3f);
  EXPECT_GT(sphereDifference(*textured, *full), 0.05f) << "the texture changes the image";
}

TEST(GlassSphereTool, ThicknessTextureScalesTheThicknessFactor) {
  // Its green channel multiplies thicknessFactor: the path through the volume, and with it
  // the absorption, halves (before, the texture was ignored). (Without absorption a
  // distant environment seen through a sphere does not depend on its size.)
  const fs::path sky = writeSky("two_tone_small", twoToneRadiance, 512);
  const std::string absorbing = R"(, "attenuationColor": [0.5, 0.8, 0.9], "attenuationDistance": 1)";
  const std::string on = R"("transmissionFactor": 1)";
  const auto textured = renderMaterial(
      "thickness_map", transmissive(on, R"("thicknessFactor": 2, "thicknessTexture": {"index": 0})" + absorbing), sky,
      glm::vec3(1.0f, kHalfByte, 1.0f));
  const auto factor = renderMaterial(
      "thickness_half", transmissive(on, R"("thicknessFactor": )" + std::to_string(2.0f * kHalfByte) + absorbing), sky);
  const auto full = renderMaterial("thickness_full", transmissive(on, R"("thicknessFactor": 2)" + absorbing), sky);
  ASSERT_TRUE(textured && factor && full);
  EXPECT_LT(sphereDifference(*textured, *factor), 1e-3f);
  EXPECT_GT(sphereDifference(*textured, *full), 0.05f) << "the texture changes the image";
}

// Stripes of longitude: a blur shows.
glm::vec3 stripedRadiance(const glm::vec3& d) {
  return glm::vec3(std::sin(24.0f * std::atan2(d.x, -d.z)) > 0.0f ? 2.0f : 0.2f);
}

TEST(GlassSphereTool, RoughTransmissionBlursByRoughnessScaledWithTheIor) {
  // Thin-walled, no reflection (specularFactor 0): every pixel is the environment behind,
  // blurred by roughness x clamp(2 ior - 2, 0, 1) (KHR_materials_volume's reference, as
  // Filament and the glTF sample viewer do it). Before, the IOR did not scale the blur.
  const fs::path sky = writeSky("stripes", stripedRadiance, 512);
  const std::string noReflection = R"(, "KHR_materials_specular": {"specularFactor": 0})";
  const std::string on = R"("transmissionFactor": 1)";
  const auto ior125 = renderMaterial("rough_ior125", transmissive(on, "", 0.6f, 1.25f, noReflection), sky);
  const auto equivalent = renderMaterial("rough_equivalent", transmissive(on, "", 0.3f, 1.5f, noReflection), sky);
  const auto ior15 = renderMaterial("rough_ior15", transmissive(on, "", 0.6f, 1.5f, noReflection), sky);
  const auto ior1 = renderMaterial("rough_ior1", transmissive(on, "", 0.6f, 1.0f, noReflection), sky);
  const auto sharp = renderMaterial("rough_sharp", transmissive(on, "", 0.0f, 1.5f, noReflection), sky);
  ASSERT_TRUE(ior125 && equivalent && ior15 && ior1 && sharp);
  EXPECT_LT(sphereDifference(*ior125, *equivalent), 1e-3f) << "0.6 at IOR 1.25 blurs as 0.3 at 1.5";
  EXPECT_LT(sphereDifference(*ior1, *sharp), 1e-3f) << "IOR 1 does not blur";
  EXPECT_GT(sphereDifference(*ior125, *ior15), 0.05f) << "the IOR changes the blur";
}

}  // namespace
}  // namespace prism
