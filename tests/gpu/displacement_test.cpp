// Displacement mapping: a sphere displaced by a constant height h, tessellated or by its
// own vertices, covers the disc of the analytic radius r + h; tessellation keeps the
// mesh's winding (a sphere inside it stays hidden); a cube with shared corners displaced
// by a varying height map shows no background inside its silhouette (no cracks).
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

#include "forward_scenes.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class DisplacementTest : public test::ForwardRenderTest {
 protected:
  static constexpr uint32_t kSize = 96;

  // Unlit, emissive: a pixel is covered exactly when it is not black.
  static scene::Material glowing(const glm::vec3& color) {
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f};
    m.emissive = color;
    return m;
  }

  Result<render::Frame> render(const scene::Scene& scene, const math::ViewCamera& camera) {
    static const CubeRgba32f black = test::uniformCube(8, glm::vec3(0.0f));
    return renderLinear(scene, black, camera, kSize, kSize);
  }

  static uint32_t covered(const ImageRgba32f& image) {
    uint32_t count = 0;
    for (uint32_t i = 0; i < image.width * image.height; ++i) count += image.pixels[i * 4 + 1] > 0.5f ? 1 : 0;
    return count;
  }
};

TEST_F(DisplacementTest, ConstantHeightGrowsTheSilhouetteToRadiusPlusHeight) {
  constexpr float kRadius = 1.0f, kHeight = 0.25f;
  // A narrow field of view from far away: the disc's image radius is r tan-projected.
  const math::ViewCamera camera = math::lookAtCamera({0, 0, 20}, glm::vec3(0.0f), 0.15f, 1.0f, 1.0f, 50.0f);
  auto discPixels = [&](float radius) {
    const float angular = std::asin(radius / 20.0f);  // the cone the sphere fills
    const float pixels = std::tan(angular) / std::tan(0.075f) * (kSize / 2.0f);
    return glm::pi<float>() * pixels * pixels;
  };
  for (const scene::Displacement mode : {scene::Displacement::Tessellation, scene::Displacement::Vertex}) {
    scene::Scene scene;
    scene::Material m = glowing({0, 1, 0});
    m.displacement = mode;
    m.displacementScale = kHeight;  // no height map: height 1 everywhere
    m.displacementEdgePixels = 4.0f;
    scene.materials.push_back(m);
    scene::MeshBuilder builder(scene);
    builder.sphere(glm::vec3(0.0f), kRadius, 48, 96, 0);
    builder.finish("sphere");
    auto frame = render(scene, camera);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    const float expected = discPixels(kRadius + kHeight), undisplaced = discPixels(kRadius);
    const char* name = mode == scene::Displacement::Tessellation ? "tessellated" : "vertex-displaced";
    EXPECT_NEAR(float(covered(frame->image)), expected, 0.015f * expected)
        << name << ": the disc of r + h has " << expected << " pixels, r alone " << undisplaced;
  }
}

TEST_F(DisplacementTest, TessellationKeepsTheWindingSoBackFacesStayCulled) {
  // A red sphere inside a green tessellated one: with the right winding only green shows.
  scene::Scene scene;
  scene::Material outer = glowing({0, 1, 0});
  outer.displacement = scene::Displacement::Tessellation;
  outer.displacementScale = 0.1f;
  scene.materials = {outer, glowing({1, 0, 0})};
  scene::MeshBuilder builder(scene);
  builder.sphere(glm::vec3(0.0f), 1.0f, 16, 32, 0);
  builder.sphere(glm::vec3(0.0f), 0.5f, 16, 32, 1);
  builder.finish("spheres");
  const math::ViewCamera camera = math::lookAtCamera({0, 0, 4}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);
  auto frame = render(scene, camera);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const float* centre = frame->image.at(kSize / 2, kSize / 2);
  EXPECT_GT(centre[1], 0.5f);
  EXPECT_LT(centre[0], 0.5f) << "the inner sphere shows through: front faces were culled";
}

TEST_F(DisplacementTest, CubeWithSharedCornersHasNoCracks) {
  // Eight shared corners, normals along the diagonals, uv from x + z and y + z: the six
  // faces meet on shared edges, tessellated and displaced by a varying height map.
  scene::Scene scene;
  scene::Material m = glowing({0, 1, 0});
  m.displacement = scene::Displacement::Tessellation;
  m.displacementScale = 0.3f;
  m.displacementEdgePixels = 6.0f;
  m.heightTexture.texture = 0;
  ImageRgba32f height = ImageRgba32f::filled(32, 32, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 32; ++y) {
    for (uint32_t x = 0; x < 32; ++x) {
      height.at(x, y)[0] = 0.5f + 0.5f * std::sin(0.7f * float(x)) * std::cos(0.45f * float(y));
    }
  }
  scene.images.push_back(height);
  scene.textures.push_back(scene::Texture{0});
  scene.materials.push_back(m);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p(i & 1 ? 0.7f : -0.7f, i & 2 ? 0.7f : -0.7f, i & 4 ? 0.7f : -0.7f);
    scene.vertices.push_back(
        {p, glm::normalize(p), {0.5f + 0.35f * (p.x + p.z), 0.5f + 0.35f * (p.y + p.z)}});
  }
  // Counter-clockwise seen from outside.
  scene.indices = {1, 3, 7, 1, 7, 5, 0, 4, 6, 0, 6, 2, 2, 6, 7, 2, 7, 3,
                   0, 1, 5, 0, 5, 4, 4, 5, 7, 4, 7, 6, 0, 2, 3, 0, 3, 1};
  scene.meshes.push_back({"cube", {{0, uint32_t(scene.indices.size()), 0}}});
  scene.instances.push_back({0, glm::mat4(1.0f)});
  const math::ViewCamera camera =
      math::lookAtCamera({2.2f, 1.6f, 3.0f}, glm::vec3(0.0f), 0.7f, 1.0f, 0.1f, 20.0f);
  auto frame = render(scene, camera);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  // Every pixel whose ray meets the undisplaced cube (slab test) must be covered: the
  // displacement only moves outward.
  uint32_t inside = 0, holes = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
      const glm::vec3 t0 = (glm::vec3(-0.69f) - camera.eye) / ray, t1 = (glm::vec3(0.69f) - camera.eye) / ray;
      const glm::vec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
      if (std::max({near.x, near.y, near.z}) > std::min({far.x, far.y, far.z})) continue;
      ++inside;
      if (frame->image.at(x, y)[1] < 0.5f) ++holes;
    }
  }
  EXPECT_GT(inside, 1500u);
  EXPECT_EQ(holes, 0u) << "background pixels inside the displaced cube";
}

}  // namespace
}  // namespace prism
