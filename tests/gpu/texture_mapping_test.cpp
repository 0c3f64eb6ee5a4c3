// The texture-mapping family in the forward pass, each against a CPU reference: procedural
// patterns and a baked 3D texture at the object-space position (math/procedural, scene/
// volume_texture), a light map on the second uv set, and alpha BLEND composited back to
// front whatever the scene's draw order. Surfaces are read through the classic model's
// ambient term under a white environment (E / pi = 1): the pixel is the base colour.
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "forward_scenes.hpp"
#include "scene/mesh_builder.hpp"
#include "scene/volume_texture.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class TextureMappingTest : public test::ForwardRenderTest {
 protected:
  static constexpr uint32_t kSize = 64;
  const math::ViewCamera camera_ = math::lookAtCamera({0, 0, 3}, glm::vec3(0.0f), 0.9f, 1.0f, 0.1f, 20.0f);
  // Rotated and moved, so object space is not world space.
  const glm::mat4 world_ =
      glm::rotate(glm::translate(glm::mat4(1.0f), {0.3f, -0.2f, 0.0f}), 0.4f, glm::vec3(0.0f, 0.0f, 1.0f));

  // The base colour as the pixel shows it: ambient only.
  static scene::Material unlit() {
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 1.0f, .diffuse = 0.0f, .specular = 0.0f};
    return m;
  }

  // A quad 2 half x 2 half in the z = 0 plane of its object space, under world_ (the
  // default fills the view).
  scene::Scene panel(const scene::Material& material, float half = 3.0f) const {
    scene::Scene scene;
    scene.materials.push_back(material);
    scene::MeshBuilder builder(scene);
    builder.quad({-half, -half, 0}, {2 * half, 0, 0}, {0, 2 * half, 0}, 0);
    builder.finish("panel", world_);
    return scene;
  }

  Result<render::Frame> render(const scene::Scene& scene) {
    static const CubeRgba32f white = test::uniformCube(8, glm::vec3(1.0f));
    return renderLinear(scene, white, camera_, kSize, kSize);
  }

  // Where pixel (x, y)'s ray meets the panel, in its object space.
  glm::vec3 objectHit(uint32_t x, uint32_t y) const {
    const glm::vec3 ray = test::pixelRay(camera_, x, y, kSize, kSize);
    const glm::vec3 hit = camera_.eye + ray * (-camera_.eye.z / ray.z);
    return glm::vec3(glm::inverse(world_) * glm::vec4(hit, 1.0f));
  }

  // The share of pixels within `tolerance` (relative, per channel) of `expected`.
  template <typename Expected>
  double shareWithin(const ImageRgba32f& image, Expected expected, float tolerance) const {
    uint32_t good = 0;
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const glm::vec3 want = expected(x, y);
        bool ok = true;
        for (int c = 0; c < 3; ++c)
          ok &= std::abs(image.at(x, y)[c] - want[c]) <= tolerance * std::max(want[c], 0.05f);
        good += ok ? 1 : 0;
      }
    }
    return double(good) / double(kSize * kSize);
  }
};

TEST_F(TextureMappingTest, ProceduralPatternsMatchTheCpuReference) {
  const scene::Pattern patterns[] = {scene::Pattern::Checker,       scene::Pattern::ValueNoise,
                                     scene::Pattern::GradientNoise, scene::Pattern::Fbm,
                                     scene::Pattern::Marble,        scene::Pattern::Wood};
  for (const scene::Pattern pattern : patterns) {
    scene::Material m = unlit();
    m.procedural = {pattern, {0.9f, 0.8f, 0.3f}, {0.1f, 0.2f, 0.6f}, 2.5f, 4};
    auto frame = render(panel(m));
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    const double matching = shareWithin(
        frame->image,
        [&](uint32_t x, uint32_t y) { return scene::proceduralColor(m.procedural, objectHit(x, y)); }, 0.01f);
    // Only pixels on a discontinuity (checker edges, wood's ring wrap) could pick the other
    // side; measured 100% for every pattern.
    EXPECT_GT(matching, 0.99) << "pattern " << int(pattern);
    // And the pattern is not the same everywhere: the reference must tell positions apart.
    const glm::vec3 a = scene::proceduralColor(m.procedural, objectHit(10, 10));
    const glm::vec3 b = scene::proceduralColor(m.procedural, objectHit(50, 40));
    EXPECT_GT(glm::length(a - b), 0.02f) << "pattern " << int(pattern);
  }
}

TEST_F(TextureMappingTest, VolumeTextureIsSampledAtTheObjectSpacePosition) {
  // A 16^3 baked marble block, repeated every 2 object units: the panel is a slice of it.
  scene::Material m = unlit();
  m.volumeTexture = {0, glm::vec3(0.5f), glm::vec3(0.25f, 0.5f, 0.3f)};
  scene::Scene scene = panel(m);
  scene.volumes.push_back(
      scene::bakeVolume({scene::Pattern::Marble, {0.95f, 0.93f, 0.9f}, {0.2f, 0.25f, 0.35f}, 3.0f, 4}, 16));
  auto frame = render(scene);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  auto expected = [&](uint32_t x, uint32_t y) {
    return glm::vec3(scene::sampleVolume(scene.volumes[0],
                                         objectHit(x, y) * m.volumeTexture.scale + m.volumeTexture.offset));
  };
  EXPECT_GT(shareWithin(frame->image, expected, 0.01f), 0.995);  // measured 100%
  // Sampled at world positions instead, the slice would not match (2% of pixels do).
  auto atWorld = [&](uint32_t x, uint32_t y) {
    const glm::vec3 world = glm::vec3(world_ * glm::vec4(objectHit(x, y), 1.0f));
    return glm::vec3(
        scene::sampleVolume(scene.volumes[0], world * m.volumeTexture.scale + m.volumeTexture.offset));
  };
  EXPECT_LT(shareWithin(frame->image, atWorld, 0.01f), 0.5);
}

TEST_F(TextureMappingTest, LightMapOnTheSecondUvSetMultipliesDiffuseLight) {
  // Base colour: 2 x 2 texels on uv; light map: 2 x 2 texels on uv1 = (1 - u, v), factor
  // 0.8: each quadrant shows base(uv) x light(1 - u, v) x 0.8.
  ImageRgba32f base = ImageRgba32f::filled(2, 2, 1, 1, 1), light = ImageRgba32f::filled(2, 2, 1, 1, 1);
  const float baseValues[4] = {1.0f, 0.5f, 0.25f, 0.75f}, lightValues[4] = {0.2f, 0.4f, 0.6f, 0.9f};
  for (uint32_t i = 0; i < 4; ++i) {
    base.at(i % 2, i / 2)[0] = base.at(i % 2, i / 2)[1] = baseValues[i];
    light.at(i % 2, i / 2)[1] = light.at(i % 2, i / 2)[2] = lightValues[i];
  }
  scene::Material m = unlit();
  m.baseColorTexture.texture = 0;
  m.lightMapTexture.texture = 1;
  m.lightMapFactor = glm::vec3(0.8f);
  scene::Scene scene = panel(m, 2.0f);
  const auto nearest = scene::Filter::Nearest;
  scene.images = {base, light};
  scene.textures = {{0, nearest, nearest, nearest}, {1, nearest, nearest, nearest}};
  for (scene::Vertex& v : scene.vertices) v.uv1 = {1.0f - v.uv.x, v.uv.y};
  auto frame = render(scene);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  auto expected = [&](uint32_t x, uint32_t y) {
    const glm::vec3 p = objectHit(x, y);
    const glm::vec2 uv = (glm::vec2(p) + 2.0f) / 4.0f;                           // the quad's uv
    if (uv.x < 0 || uv.x >= 1 || uv.y < 0 || uv.y >= 1) return glm::vec3(1.0f);  // the white sky
    auto texel = [](const ImageRgba32f& image, glm::vec2 t) {
      return image.at(uint32_t(t.x * 2), uint32_t(t.y * 2));
    };
    const float* b = texel(base, uv);
    const float* l = texel(light, {1.0f - uv.x, uv.y});
    return glm::vec3(b[0], b[1], b[2]) * glm::vec3(l[0], l[1], l[2]) * 0.8f;
  };
  // Texel edges could fall inside pixels and take either texel; measured 100%.
  EXPECT_GT(shareWithin(frame->image, expected, 0.01f), 0.97);
  m.lightMapTexture.texture = -1;
  scene.materials[0] = m;
  auto unmapped = render(scene);
  ASSERT_TRUE(unmapped.ok());
  EXPECT_LT(shareWithin(unmapped->image, expected, 0.01f), 0.2) << "without the light map (measured 0.8%)";
}

TEST_F(TextureMappingTest, AlphaBlendCompositesBackToFrontInEitherDrawOrder) {
  // Two emissive half-transparent quads over a sky of 0.2: near red (alpha 0.5) in front of
  // far blue (alpha 0.6). Back to front: red over (blue over sky).
  auto layer = [](const glm::vec3& emissive, float alpha) {
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f};
    m.emissive = emissive;
    m.baseColor.a = alpha;
    m.alphaMode = scene::AlphaMode::Blend;
    m.doubleSided = true;
    return m;
  };
  const glm::vec3 red(1.0f, 0.0f, 0.0f), blue(0.0f, 0.0f, 1.0f), sky(0.2f);
  const glm::vec3 expected = 0.5f * red + 0.5f * (0.6f * blue + 0.4f * sky);
  for (const bool nearFirst : {true, false}) {
    for (const uint32_t samples : {1u, passes::ForwardPass::kMsaaSamples}) {  // 4x: forward.blended resolves
      scene::Scene scene;
      scene.materials = {layer(red, 0.5f), layer(blue, 0.6f)};
      scene::MeshBuilder builder(scene);
      for (const uint32_t material : nearFirst ? std::vector<uint32_t>{0, 1} : std::vector<uint32_t>{1, 0}) {
        const float z = material == 0 ? 0.5f : -0.5f;
        builder.quad({-3, -3, z}, {6, 0, 0}, {0, 6, 0}, material);
        builder.finish(material == 0 ? "near" : "far");
      }
      const CubeRgba32f grey = test::uniformCube(8, sky);
      passes::ForwardSettings settings;
      settings.samples = samples;
      auto frame = renderLinear(scene, grey, camera_, kSize, kSize, settings);
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      const float* centre = frame->image.at(32, 32);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(centre[c], expected[c], 2e-3f)
            << "channel " << c << (nearFirst ? ", near first" : ", far first") << ", " << samples
            << " samples";
      }
    }
  }
}

TEST_F(TextureMappingTest, BlendedDrawsSortFarthestFirst) {
  scene::Scene scene;
  scene::Material blended;
  blended.alphaMode = scene::AlphaMode::Blend;
  scene.materials = {blended, scene::Material{}};
  scene::MeshBuilder builder(scene);
  for (const float z : {1.0f, -2.0f, 0.0f}) {
    builder.quad({-1, -1, z}, {2, 0, 0}, {0, 2, 0}, 0);
    builder.finish("blended");
  }
  builder.quad({-1, -1, -5}, {2, 0, 0}, {0, 2, 0}, 1);  // opaque: not in the list
  builder.finish("opaque");
  auto gpu = scene::GpuScene::upload(context(), scene);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  EXPECT_EQ(passes::ForwardPass::blendedBackToFront(gpu->view(), {0, 0, 3}),
            (std::vector<uint32_t>{1, 2, 0}));
  EXPECT_EQ(passes::ForwardPass::blendedBackToFront(gpu->view(), {0, 0, -9}),
            (std::vector<uint32_t>{0, 2, 1}));
}

TEST_F(TextureMappingTest, BadVolumesAreErrorsNamingTheVolume) {
  scene::Scene scene;
  scene.volumes.push_back(scene::Volume{4, 4, 4, std::vector<glm::vec4>(63)});
  auto uploaded = scene::GpuScene::upload(context(), scene);
  ASSERT_FALSE(uploaded.ok());
  EXPECT_NE(uploaded.error().message.find("scene.volume0: 63 voxels for a 4x4x4 volume"), std::string::npos)
      << uploaded.error().message;
  scene.volumes[0] = scene::Volume{1u << 20, 1, 1, {}};
  uploaded = scene::GpuScene::upload(context(), scene);
  ASSERT_FALSE(uploaded.ok());
  EXPECT_NE(uploaded.error().message.find("exceeds the device's 3D image limit"), std::string::npos)
      << uploaded.error().message;
}

}  // namespace
}  // namespace prism
