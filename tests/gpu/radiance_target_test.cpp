// The colour formats a host may draw the forward pass and the sky into (ForwardSettings::
// colorFormat): RGBA16F and B10G11R11 agree with RGBA32F within their precision, glass
// refraction included (the direction-coded environment stays RGBA32F, since a half cube
// moves exit directions), and radiance past a format's largest finite value is written
// as that value, never Inf. A format the passes cannot write is refused by name. A
// photographed sun through half cubes pre-exposed to fit (ibl/cube_storage.hpp), drawn
// pre-exposed into each format, agrees with float32 everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "forward_scenes.hpp"
#include "prism/ibl/cube_storage.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

constexpr uint32_t kWidth = 96, kHeight = 64;

// A gold sphere and a solid glass sphere in front of the sky.
scene::Scene metalAndGlass() {
  scene::Scene scene;
  scene::Material gold;
  gold.baseColor = {1.0f, 0.78f, 0.34f, 1.0f};
  gold.metallic = 1.0f;
  gold.roughness = 0.3f;
  scene::Material glass;
  glass.roughness = 0.0f;
  glass.transmission = 1.0f;
  glass.ior = 1.5f;
  glass.thickness = 1.0f;
  scene.materials = {gold, glass};
  scene::MeshBuilder builder(scene);
  builder.sphere({-0.6f, 0.0f, 0.0f}, 0.5f, 24, 48, 0);
  builder.sphere({0.6f, 0.0f, 0.0f}, 0.5f, 24, 48, 1);
  builder.finish("spheres");
  return scene;
}

const math::ViewCamera kCamera = math::lookAtCamera({0.0f, 0.3f, 3.0f}, glm::vec3(0.0f), 0.8f, 1.5f, 0.1f, 20.0f);

class RadianceTargetTest : public test::ForwardRenderTest {
 protected:
  Result<render::Frame> render(const CubeRgba32f& environment, VkFormat format) {
    passes::ForwardSettings settings;
    settings.colorFormat = format;
    return renderLinear(metalAndGlass(), environment, kCamera, kWidth, kHeight, settings);
  }
};

TEST_F(RadianceTargetTest, HalfAndPackedTargetsMatchTheFloatTargetWithinTheirPrecision) {
  // Direction-coded: each channel tells one component of where the light came from.
  const CubeRgba32f directions =
      test::cubeFromDirections(64, [](const glm::vec3& d) { return 0.5f + 0.5f * d + 0.05f; });
  auto reference = render(directions, VK_FORMAT_R32G32B32A32_SFLOAT);
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  // One step of the format's mantissa, relative (Vulkan lets a colour write round or
  // truncate): half keeps 10 bits, B10G11R11 6 (red, green) and 5 (blue).
  const struct {
    VkFormat format;
    glm::vec3 step;
  } targets[] = {{VK_FORMAT_R16G16B16A16_SFLOAT, glm::vec3(1.0f / 1024.0f)},
                 {VK_FORMAT_B10G11R11_UFLOAT_PACK32, glm::vec3(1.0f / 64.0f, 1.0f / 64.0f, 1.0f / 32.0f)}};
  for (const auto& target : targets) {
    auto frame = render(directions, target.format);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    double worst[3] = {0.0, 0.0, 0.0};
    uint32_t differing = 0;
    for (uint32_t y = 0; y < kHeight; ++y) {
      for (uint32_t x = 0; x < kWidth; ++x) {
        const float* want = reference->image.at(x, y);
        const float* got = frame->image.at(x, y);
        for (int c = 0; c < 3; ++c) {
          ASSERT_TRUE(std::isfinite(got[c]));
          const double relative = std::abs(got[c] - want[c]) / std::max(want[c], 1e-3f);
          worst[c] = std::max(worst[c], relative);
          if (got[c] != want[c]) ++differing;
          EXPECT_LE(relative, target.step[c]) << "pixel " << x << "," << y << " channel " << c;
        }
      }
    }
    EXPECT_GT(differing, 100u) << "the frame was not drawn in the narrower format";
    std::printf("format %d: worst relative difference r %.2e g %.2e b %.2e\n", int(target.format), worst[0],
                worst[1], worst[2]);
  }
}

// lavapipe's own conversion saturates too, so here this holds even without the shaders'
// clamp (tried); the clamp is for devices whose conversion writes Inf, as Vulkan allows.
TEST_F(RadianceTargetTest, RadiancePastAFormatsMaximumIsWrittenAsThatMaximumNeverInf) {
  const CubeRgba32f blinding = test::uniformCube(16, glm::vec3(1.0e6f));
  const struct {
    VkFormat format;
    glm::vec3 largest;
  } targets[] = {{VK_FORMAT_R16G16B16A16_SFLOAT, glm::vec3(65504.0f)},
                 {VK_FORMAT_B10G11R11_UFLOAT_PACK32, glm::vec3(65024.0f, 65024.0f, 64512.0f)}};
  for (const auto& target : targets) {
    auto frame = render(blinding, target.format);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    uint32_t atMaximum = 0;
    for (uint32_t y = 0; y < kHeight; ++y) {
      for (uint32_t x = 0; x < kWidth; ++x) {
        const float* p = frame->image.at(x, y);
        for (int c = 0; c < 3; ++c) {
          ASSERT_TRUE(std::isfinite(p[c])) << "pixel " << x << "," << y << " is not finite";
          ASSERT_LE(p[c], target.largest[c]);
        }
        if (p[0] == target.largest[0] && p[1] == target.largest[1] && p[2] == target.largest[2]) ++atMaximum;
      }
    }
    // The sky everywhere but the spheres; the gold sphere reflects it past the maximum too.
    EXPECT_GT(atMaximum, kWidth * kHeight / 2) << "format " << int(target.format);
  }
}

// city.exr (Debian's blender-data), exposed 2 stops up: its small sun at 1.4e5 (photographed
// suns reach 1e5-1e9), past half's range, over a daylight sky.
TEST_F(RadianceTargetTest, APhotographedSunThroughPreExposedHalfCubesMatchesFloat32InEveryFormat) {
  const std::filesystem::path city = "/usr/share/blender/datafiles/studiolights/world/city.exr";
  ASSERT_TRUE(std::filesystem::exists(city))
      << city << " is missing: third_party/install-deps.sh installs blender-data";
  auto photograph = loadImage(city);
  ASSERT_TRUE(photograph.ok()) << photograph.error().message;
  for (float& v : photograph->pixels) v = 4.0f * std::max(v, 0.0f);  // less its few negative texels
  // As it is, the probe does not fit half: refused by name, and fitted by a lower scale.
  ASSERT_GT(ibl::brightestProbeValue(*photograph), ibl::CubeStorage::kHalfMax);
  auto refused = ibl::fitCubeStorage(*photograph, {}, city.string());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find(city.string() + ": its probe reaches"), std::string::npos);
  auto storage = ibl::fitCubeStorage(*photograph, {}, city.string(), ibl::Overrange::Rescale);
  ASSERT_TRUE(storage.ok()) << storage.error().message;
  ASSERT_LT(storage->scale, 1.0f);

  auto gpu = scene::GpuScene::upload(context(), metalAndGlass());
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  render::EnvironmentSource source;
  source.kind = render::EnvironmentSource::Kind::Image;
  source.image = &*photograph;
  source.size = 64;
  // The spheres, and the sun itself in the sky (its direction from a copy it is taken out of).
  ImageRgba32f withoutSun = *photograph;
  auto sun = extractSun(withoutSun, city.string());
  ASSERT_TRUE(sun.ok()) << sun.error().message;
  const glm::vec3 eye = kCamera.eye;
  for (const math::ViewCamera& camera :
       {kCamera, math::lookAtCamera(eye, eye + sun->direction, 0.8f, 1.5f, 0.1f, 20.0f)}) {
    const auto draw = [&](const ibl::CubeStorage& cubes, VkFormat format) {
      render::FrameSettings frame;
      frame.width = kWidth;
      frame.height = kHeight;
      frame.forward.camera = camera;
      frame.forward.colorFormat = format;
      frame.forward.preExposure = cubes.scale;  // the frame at the cubes' exposure (the view takes it back out)
      frame.tonemap.mapping = math::Tonemap::None;
      frame.linearOutput = true;
      frame.probe.storage = cubes;
      return renderer().render(context(), *gpu, source, frame);
    };
    auto reference = draw(ibl::CubeStorage::float32(), VK_FORMAT_R32G32B32A32_SFLOAT);
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    // Half cubes at the fitted scale, and one rounding of the target's mantissa.
    const struct {
      VkFormat format;
      float tolerance;
    } targets[] = {{VK_FORMAT_R32G32B32A32_SFLOAT, 2.0f / 1024.0f},
                   {VK_FORMAT_R16G16B16A16_SFLOAT, 3.0f / 1024.0f},
                   {VK_FORMAT_B10G11R11_UFLOAT_PACK32, 2.0f / 32.0f}};
    for (const auto& target : targets) {
      auto frame = draw(*storage, target.format);
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      double worst = 0.0, brightest = 0.0;
      for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
          const float* want = reference->image.at(x, y);
          const float* got = frame->image.at(x, y);
          for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(std::isfinite(got[c])) << "pixel " << x << "," << y;
            const double relative = std::abs(got[c] - want[c]) / std::max(want[c], 1e-2f);
            worst = std::max(worst, relative);
            brightest = std::max(brightest, double(want[c]));
            ASSERT_LE(relative, target.tolerance)
                << "format " << int(target.format) << " pixel " << x << "," << y << " channel " << c << ": "
                << got[c] << " vs " << want[c];
          }
        }
      }
      std::printf(
          "city through half cubes at scale %.3g, format %d: worst relative difference %.2e (brightest "
          "%.3g)\n",
          storage->scale, int(target.format), worst, brightest);
    }
  }
}

TEST_F(RadianceTargetTest, AFormatThePassesCannotWriteIsRefusedByName) {
  auto frame = render(test::uniformCube(8, glm::vec3(1.0f)), VK_FORMAT_R8G8B8A8_UNORM);
  ASSERT_FALSE(frame.ok());
  EXPECT_NE(frame.error().message.find("colour target R8G8B8A8_UNORM: expected R32G32B32A32_SFLOAT, "
                                       "R16G16B16A16_SFLOAT or B10G11R11_UFLOAT_PACK32"),
            std::string::npos)
      << frame.error().message;
}

}  // namespace
}  // namespace prism
