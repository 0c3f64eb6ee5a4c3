#include "prism/scene/showcase_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "image/normal_from_height.hpp"
#include "math/optics.hpp"
#include "prism/scene/techniques_scene.hpp"
#include "scene/mesh_builder.hpp"

namespace prism::scene {
namespace {

constexpr float kRadius = 0.4f;
constexpr float kSpacing = 1.0f;

Material metalRough(const std::string& name, const glm::vec3& color, float metallic, float roughness) {
  Material m;
  m.name = name;
  m.baseColor = glm::vec4(color, 1.0f);
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

Material transparent(const std::string& name, float ior, float dispersion = 0.0f) {
  Material m = metalRough(name, glm::vec3(1.0f), 0.0f, 0.0f);
  m.transmission = 1.0f;
  m.ior = ior;
  m.thickness = 2.0f * kRadius;  // solid: the sphere's own diameter
  m.dispersion = dispersion;
  return m;
}

// The row scenes' point light above left of the camera, and the showcase's camera and probe.
void addKeyLightAndCamera(Scene& scene) {
  Light light;
  light.name = "key";
  light.type = LightType::Point;
  light.position = {-2.0f, 2.5f, 3.0f};
  light.intensity = 20.0f;
  scene.lights.push_back(light);
  scene.cameras = showcaseScene().cameras;
  scene.probe = glm::vec3(0.0f, 0.0f, 2.0f);
}

}  // namespace

Scene showcaseScene() {
  Scene scene;
  std::vector<Material> row[3];
  for (int i = 0; i < 5; ++i) {
    const float roughness = float(i) / 4.0f;
    const std::string suffix = "_r" + std::to_string(i * 25);
    row[0].push_back(metalRough("gold" + suffix, {1.0f, 0.78f, 0.34f}, 1.0f, roughness));
    row[1].push_back(metalRough("red_plastic" + suffix, {0.8f, 0.08f, 0.05f}, 0.0f, roughness));
  }
  row[2] = {metalRough("mirror", glm::vec3(1.0f), 1.0f, 0.0f), transparent("glass", math::ior::kGlass),
            transparent("water", math::ior::kWater), transparent("diamond", math::ior::kDiamond),
            transparent("dispersive_glass", 1.7f, 6.0f)};

  MeshBuilder spheres(scene);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 5; ++c) {
      scene.materials.push_back(row[r][c]);
      const glm::vec3 centre((float(c) - 2.0f) * kSpacing, (1.0f - float(r)) * kSpacing, 0.0f);
      spheres.sphere(centre, kRadius, 14, 28, uint32_t(scene.materials.size() - 1));
    }
  }
  spheres.finish("spheres");

  Camera camera;
  camera.name = "showcase";
  camera.world =
      glm::inverse(glm::lookAtRH(glm::vec3(0.0f, 0.0f, 5.2f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
  camera.yfov = glm::radians(40.0f);
  camera.znear = 0.1f;
  camera.zfar = 50.0f;
  scene.cameras.push_back(camera);
  scene.probe = glm::vec3(0.0f, 0.0f, 2.0f);
  return scene;
}

Scene classicScene() {
  Scene scene;
  auto classic = [&](const std::string& name, const glm::vec3& color, ClassicTerms terms) {
    Material m;
    m.name = name;
    m.model = ShadingModel::Classic;
    m.baseColor = glm::vec4(color, 1.0f);
    m.ior = math::ior::kGlass;
    m.classic = terms;
    scene.materials.push_back(m);
    return uint32_t(scene.materials.size() - 1);
  };
  const glm::vec3 orange(0.9f, 0.45f, 0.1f), white(1.0f);
  const uint32_t materials[5] = {
      classic("phong", orange, {.ambient = 0.2f, .diffuse = 0.7f, .specular = 0.5f, .shininess = 40.0f}),
      classic("reflect", white, {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f, .reflection = 1.0f}),
      classic("refract", white, {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f, .transmission = 1.0f}),
      classic("refract_white_mix", white,
              {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f, .transmission = 1.0f, .whiteMix = 0.5f}),
      classic("phong_reflect_refract", orange,
              {.ambient = 0.05f,
               .diffuse = 0.2f,
               .specular = 0.5f,
               .shininess = 60.0f,
               .reflection = 0.3f,
               .transmission = 0.7f})};
  MeshBuilder spheres(scene);
  for (int c = 0; c < 5; ++c)
    spheres.sphere({(float(c) - 2.0f) * kSpacing, 0.0f, 0.0f}, kRadius, 14, 28, materials[c]);
  spheres.finish("spheres");

  addKeyLightAndCamera(scene);
  return scene;
}

Scene surfaceDetailScene() {
  Scene scene;
  // Raised square tiles with soft bevels: 8 x 4 over the sphere's uv (u wraps around).
  const ImageRgba32f height = raisedTiles(128, 8, 4);
  scene.images = {height, normalMapFromHeight(height, 0.02f)};
  scene.textures = {Texture{0}, Texture{1}};
  auto plastic = [&](const std::string& name) {
    Material m;
    m.name = name;
    m.baseColor = glm::vec4(0.8f, 0.1f, 0.06f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 0.35f;
    return m;
  };
  Material bump = plastic("bump"), normal = plastic("normal_map"), tessellated = plastic("tessellated"),
           vertex = plastic("vertex_displaced"), occlusion = plastic("parallax_occlusion"),
           relief = plastic("relief");
  bump.heightTexture.texture = 0;
  bump.bumpScale = 0.02f;
  normal.normalTexture.texture = 1;
  for (Material* displaced : {&tessellated, &vertex, &occlusion, &relief}) {
    displaced->heightTexture.texture = 0;
    displaced->displacementScale = 0.04f;
  }
  tessellated.displacement = Displacement::Tessellation;
  vertex.displacement = Displacement::Vertex;
  occlusion.parallax = Parallax::Occlusion;
  relief.parallax = Parallax::Relief;
  scene.materials = {bump, normal, tessellated, vertex, occlusion, relief};
  MeshBuilder spheres(scene);
  for (uint32_t c = 0; c < 6; ++c) {
    const uint32_t rings = c == 3 ? 96 : 14;  // the vertex path needs its own dense mesh
    spheres.sphere({(float(c) - 2.5f) * kSpacing, 0.0f, 0.0f}, kRadius, rings, 2 * rings, c);
  }
  spheres.finish("spheres");
  addKeyLightAndCamera(scene);
  return scene;
}

}  // namespace prism::scene
