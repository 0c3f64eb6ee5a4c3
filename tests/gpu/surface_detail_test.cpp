// Surface detail in the forward pass: a height map bump-mapped in the shader shades like
// the normal map Prism derives from it on the CPU; a constant normal-map texel tilts the
// Lambert term exactly as T x + B y + N z says, with the bitangent sign and normalScale
// respected. Lit by one directional light through the classic model's diffuse term only.
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

#include "forward_scenes.hpp"
#include "image/normal_from_height.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class SurfaceDetailTest : public test::ForwardRenderTest {
 protected:
  static constexpr uint32_t kSize = 64;
  const glm::vec3 kToLight = glm::normalize(glm::vec3(0.5f, 0.3f, 1.0f));

  // A 4 x 4 quad facing +Z (tangent +X, bitangent +Y), diffuse only, one texture.
  static scene::Scene panel(const ImageRgba32f& texture, bool heightMap, float scale, float tangentSign = 1.0f) {
    scene::Scene scene;
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 0.0f, .diffuse = 1.0f, .specular = 0.0f};
    scene.images.push_back(texture);
    scene.textures.push_back(scene::Texture{0});
    (heightMap ? m.heightTexture : m.normalTexture).texture = 0;
    (heightMap ? m.bumpScale : m.normalScale) = scale;
    scene.materials.push_back(m);
    scene::MeshBuilder builder(scene);
    builder.quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0}, 0);
    builder.finish("panel");
    for (scene::Vertex& v : scene.vertices) v.tangent.w = tangentSign;
    return scene;
  }

  Result<render::Frame> render(const scene::Scene& lit) {
    scene::Scene scene = lit;
    scene::Light sun;
    sun.type = scene::LightType::Directional;
    sun.direction = -kToLight;
    scene.lights.push_back(sun);
    static const CubeRgba32f black = test::cubeFromDirections(8, [](const glm::vec3&) { return glm::vec3(0.0f); });
    const math::ViewCamera camera = math::lookAtCamera({0, 0, 4}, glm::vec3(0.0f), 0.9f, 1.0f, 0.1f, 20.0f);
    return renderLinear(scene, black, camera, kSize, kSize);
  }
};

TEST_F(SurfaceDetailTest, BumpMappingShadesLikeTheNormalMapDerivedFromItsHeights) {
  ImageRgba32f height = ImageRgba32f::filled(64, 64, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      const float u = float(x) / 64.0f, v = float(y) / 64.0f;
      height.at(x, y)[0] = 0.5f + 0.25f * std::sin(glm::two_pi<float>() * 2.0f * u) *
                                      std::cos(glm::two_pi<float>() * 3.0f * v);
    }
  }
  constexpr float kBump = 0.08f;
  auto bumped = render(panel(height, true, kBump));
  auto mapped = render(panel(normalMapFromHeight(height, kBump), false, 1.0f));
  auto flat = render(panel(ImageRgba32f::filled(1, 1, 0.5f, 0.5f, 1.0f, 1.0f), false, 1.0f));
  ASSERT_TRUE(bumped.ok() && mapped.ok() && flat.ok());
  float worst = 0.0f, lo = 1e9f, hi = -1e9f, bumpVersusFlat = 0.0f;
  for (uint32_t y = 8; y < kSize - 8; ++y) {  // inside the panel
    for (uint32_t x = 8; x < kSize - 8; ++x) {
      const float b = bumped->image.at(x, y)[0], n = mapped->image.at(x, y)[0];
      worst = std::max(worst, std::abs(b - n));
      lo = std::min(lo, b);
      hi = std::max(hi, b);
      bumpVersusFlat = std::max(bumpVersusFlat, std::abs(b - flat->image.at(x, y)[0]));
    }
  }
  EXPECT_NEAR(flat->image.at(32, 32)[0], kToLight.z, 1e-3f) << "a flat normal map leaves N alone";
  EXPECT_GT(hi - lo, 0.15f) << "the bumps shade visibly";
  EXPECT_GT(bumpVersusFlat, 0.08f);
  // Both take central differences a texel apart; they differ only in what is filtered
  // (heights, or normals already normalized) between texel centres.
  EXPECT_LT(worst, 0.005f) << "bump-mapped against normal-mapped (measured 0.001), Lambert radiance near 1";
}

TEST_F(SurfaceDetailTest, NormalMapTexelTiltsTheNormalInTheTangentFrame) {
  auto encoded = [](const glm::vec3& n) { return ImageRgba32f::filled(1, 1, 0.5f * n.x + 0.5f, 0.5f * n.y + 0.5f, 0.5f * n.z + 0.5f); };
  struct Case {
    glm::vec3 local;
    float scale, sign;
    glm::vec3 world;  // T = +X, N = +Z, B = sign (N x T) = sign +Y
  };
  const Case cases[] = {
      {{0.6f, 0.0f, 0.8f}, 1.0f, 1.0f, {0.6f, 0.0f, 0.8f}},
      {{0.0f, 0.6f, 0.8f}, 1.0f, 1.0f, {0.0f, 0.6f, 0.8f}},
      {{0.0f, 0.6f, 0.8f}, 1.0f, -1.0f, {0.0f, -0.6f, 0.8f}},
      {{0.6f, 0.0f, 0.8f}, 0.5f, 1.0f, glm::normalize(glm::vec3(0.3f, 0.0f, 0.8f))},
  };
  for (const Case& c : cases) {
    auto frame = render(panel(encoded(c.local), false, c.scale, c.sign));
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    // Half-float texels hold the encoding to about 1e-3.
    EXPECT_NEAR(frame->image.at(32, 32)[0], std::max(0.0f, glm::dot(glm::normalize(c.world), kToLight)), 3e-3f)
        << "local (" << c.local.x << ", " << c.local.y << ", " << c.local.z << "), scale " << c.scale
        << ", sign " << c.sign;
  }
}

}  // namespace
}  // namespace prism
