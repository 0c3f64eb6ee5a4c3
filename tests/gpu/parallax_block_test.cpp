// Parallax occlusion mapping of a known height field, checked against its geometry: a
// square block (height 1) standing on ground at depth D below a 2 x 2 panel, seen from
// straight above. Self-shadowing darkens exactly the strip of ground the block hides from
// a 45-degree light; the written depth lets an object inside the relief show where the
// view ray meets the ground, and hides it under the block.
#include <glm/geometric.hpp>

#include <cmath>

#include "forward_scenes.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class ParallaxBlockTest : public test::ForwardRenderTest {
 protected:
  static constexpr uint32_t kSize = 128;
  static constexpr float kDepth = 0.2f;       // ground below the panel, world units
  static constexpr float kBlockHalf = 0.25f;  // the block's half width, world units (uv 0.375..0.625)
  const glm::vec3 kToLight = glm::normalize(glm::vec3(-1.0f, 0.0f, 1.0f));
  const math::ViewCamera camera_ = math::lookAtCamera({0, 0, 4}, glm::vec3(0.0f), 0.55f, 1.0f, 0.1f, 20.0f);

  scene::Scene blockScene(bool shadows) const {
    ImageRgba32f height = ImageRgba32f::filled(64, 64, 0, 0, 0, 1);
    for (uint32_t y = 24; y < 40; ++y) {
      for (uint32_t x = 24; x < 40; ++x) height.at(x, y)[0] = 1.0f;
    }
    scene::Scene scene;
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 0.0f, .diffuse = 1.0f, .specular = 0.0f};
    m.heightTexture.texture = 0;
    m.parallax = scene::Parallax::Occlusion;
    m.displacementScale = kDepth;
    m.parallaxShadows = shadows;
    scene.images.push_back(height);
    const auto nearest = scene::Filter::Nearest;
    scene.textures.push_back(
        {0, nearest, nearest, nearest, scene::Wrap::ClampToEdge, scene::Wrap::ClampToEdge});
    scene.materials.push_back(m);
    scene::MeshBuilder builder(scene);
    builder.quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0);
    builder.finish("panel");
    scene.lights.push_back(test::directionalLight(-kToLight));
    return scene;
  }

  Result<render::Frame> render(const scene::Scene& scene) {
    static const CubeRgba32f black = test::uniformCube(8, glm::vec3(0.0f));
    return renderLinear(scene, black, camera_, kSize, kSize);
  }

  // Where pixel (x, y)'s view ray reaches depth z below the panel.
  glm::vec3 rayAt(uint32_t x, uint32_t y, float z) const {
    const glm::vec3 ray = test::pixelRay(camera_, x, y, kSize, kSize);
    return camera_.eye + ray * ((z - camera_.eye.z) / ray.z);
  }

  static bool insideSquare(const glm::vec3& p, float half) {
    return std::abs(p.x) < half && std::abs(p.y) < half;
  }
};

TEST_F(ParallaxBlockTest, SelfShadowingDarkensTheGroundTheBlockHides) {
  auto shadowed = render(blockScene(true));
  auto unshadowed = render(blockScene(false));
  ASSERT_TRUE(shadowed.ok()) << shadowed.error().message;
  ASSERT_TRUE(unshadowed.ok()) << unshadowed.error().message;
  // Light from -x at 45 degrees: the ground strip 0.25 < x < 0.25 + D beside the block is
  // in its shadow. Pixels near any edge are left out (the block's rim, the strip's ends).
  constexpr float kMargin = 0.03f;
  uint32_t strip = 0, stripDark = 0, lit = 0, litBright = 0, stripDarkUnshadowed = 0;
  const float lambert = kToLight.z;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 ground = rayAt(x, y, -kDepth), top = rayAt(x, y, 0.0f);
      if (!insideSquare(top, 1.0f - kMargin) || insideSquare(top, kBlockHalf + kMargin)) continue;
      if (insideSquare(ground, kBlockHalf + kMargin) && !insideSquare(ground, kBlockHalf - kMargin)) continue;
      const bool inStrip = std::abs(ground.y) < kBlockHalf - kMargin && ground.x > kBlockHalf + kMargin &&
                           ground.x < kBlockHalf + kDepth - kMargin;
      const bool nearStrip = std::abs(ground.y) < kBlockHalf + kMargin && ground.x > kBlockHalf - kMargin &&
                             ground.x < kBlockHalf + kDepth + kMargin;
      const float value = shadowed->image.at(x, y)[0];
      if (inStrip) {
        ++strip;
        stripDark += value < 0.1f * lambert ? 1 : 0;
        stripDarkUnshadowed += unshadowed->image.at(x, y)[0] < 0.1f * lambert ? 1 : 0;
      } else if (!nearStrip) {
        ++lit;
        litBright += std::abs(value - lambert) < 0.02f ? 1 : 0;
      }
    }
  }
  ASSERT_GT(strip, 100u);
  ASSERT_GT(lit, 4000u);
  // Measured: all 168 strip pixels dark, all 10,776 open ground pixels lit; with the
  // march turned off in the shader, 0 of 168 dark.
  EXPECT_GT(double(stripDark) / strip, 0.97) << stripDark << " of " << strip << " strip pixels dark";
  EXPECT_GT(double(litBright) / lit, 0.99) << litBright << " of " << lit << " open ground pixels lit";
  EXPECT_EQ(stripDarkUnshadowed, 0u) << "without self-shadowing the strip is lit";
}

TEST_F(ParallaxBlockTest, WrittenDepthShowsAnObjectInsideTheReliefOnlyOverTheGround) {
  // An emissive green square 1 wide at depth D / 2: in front of the ground, behind the
  // block's top, and behind the panel's own polygon (so without parallax depth it would
  // never show).
  scene::Scene scene = blockScene(false);
  scene::Material green;
  green.model = scene::ShadingModel::Classic;
  green.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f};
  green.emissive = {0.0f, 1.0f, 0.0f};
  scene.materials.push_back(green);
  scene::MeshBuilder builder(scene);
  builder.quad({-0.5f, -0.5f, -0.5f * kDepth}, {1, 0, 0}, {0, 1, 0}, 1);
  builder.finish("inside");
  auto frame = render(scene);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  constexpr float kMargin = 0.03f;
  uint32_t checked = 0, right = 0, greenSeen = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 at = rayAt(x, y, -0.5f * kDepth);
      const bool nearEdge =
          (insideSquare(at, 0.5f + kMargin) && !insideSquare(at, 0.5f - kMargin)) ||
          (insideSquare(at, kBlockHalf + kMargin) && !insideSquare(at, kBlockHalf - kMargin));
      if (nearEdge) continue;
      const bool expectGreen = insideSquare(at, 0.5f) && !insideSquare(at, kBlockHalf);
      const float* p = frame->image.at(x, y);
      const bool isGreen = p[1] > 0.9f && p[0] < 0.05f;
      ++checked;
      right += isGreen == expectGreen ? 1 : 0;
      greenSeen += isGreen ? 1 : 0;
    }
  }
  // Measured: 15,400 of 15,400 right (1,804 green); with the polygon's own depth written
  // instead, no green at all and 88% right.
  EXPECT_GT(greenSeen, 1500u) << "the object shows over the ground";
  EXPECT_GT(double(right) / checked, 0.995) << right << " of " << checked << " pixels";
}

}  // namespace
}  // namespace prism
