#include "prism/scene/default_scene.hpp"

#include "scene/mesh_builder.hpp"

namespace prism::scene {
namespace {

uint32_t addMaterial(Scene& scene, const std::string& name, const glm::vec3& color, float metallic = 0.0f,
                     float roughness = 0.6f, const glm::vec3& emissive = glm::vec3(0.0f)) {
  Material material;
  material.name = name;
  material.baseColor = glm::vec4(color, 1.0f);
  material.metallic = metallic;
  material.roughness = roughness;
  material.emissive = emissive;
  scene.materials.push_back(material);
  return uint32_t(scene.materials.size() - 1);
}

}  // namespace

Scene defaultScene() {
  Scene scene;
  constexpr float h = 3.0f;  // half the room
  // Wall colours, one per cube face: red, green, blue, cyan, magenta, yellow.
  const uint32_t red = addMaterial(scene, "wall_pos_x_red", {0.8f, 0.1f, 0.1f});
  const uint32_t green = addMaterial(scene, "wall_neg_x_green", {0.1f, 0.8f, 0.1f});
  const uint32_t blue = addMaterial(scene, "ceiling_pos_y_blue", {0.1f, 0.1f, 0.8f});
  const uint32_t cyan = addMaterial(scene, "floor_neg_y_cyan_checker", {0.1f, 0.8f, 0.8f});
  scene.materials[cyan].checker = true;
  const uint32_t magenta = addMaterial(scene, "wall_pos_z_magenta", {0.8f, 0.1f, 0.8f});
  const uint32_t yellow = addMaterial(scene, "wall_neg_z_yellow", {0.8f, 0.8f, 0.1f});
  const uint32_t panel =
      addMaterial(scene, "light_panel", {1.0f, 1.0f, 1.0f}, 0.0f, 1.0f, {8.0f, 7.6f, 7.0f});
  const uint32_t chrome = addMaterial(scene, "chrome", {0.95f, 0.93f, 0.88f}, 1.0f, 0.1f);
  const uint32_t plastic = addMaterial(scene, "orange_plastic", {0.9f, 0.45f, 0.1f}, 0.0f, 0.35f);
  const uint32_t stone = addMaterial(scene, "grey_stone", {0.5f, 0.5f, 0.5f}, 0.0f, 0.9f);

  MeshBuilder room(scene);
  // Walls face inward.
  room.quad({h, -h, -h}, {0, 0, 2 * h}, {0, 2 * h, 0}, red);      // +X wall
  room.quad({-h, -h, h}, {0, 0, -2 * h}, {0, 2 * h, 0}, green);   // -X wall
  room.quad({-h, h, -h}, {2 * h, 0, 0}, {0, 0, 2 * h}, blue);     // ceiling (+Y)
  room.quad({-h, -h, h}, {2 * h, 0, 0}, {0, 0, -2 * h}, cyan);    // floor (-Y)
  room.quad({h, -h, h}, {-2 * h, 0, 0}, {0, 2 * h, 0}, magenta);  // +Z wall
  room.quad({-h, -h, -h}, {2 * h, 0, 0}, {0, 2 * h, 0}, yellow);  // -Z wall
  // Two light panels just under the ceiling, facing down.
  room.quad({-2.0f, h - 0.01f, -1.0f}, {1.2f, 0, 0}, {0, 0, 2.0f}, panel);
  room.quad({0.8f, h - 0.01f, -1.0f}, {1.2f, 0, 0}, {0, 0, 2.0f}, panel);
  room.finish("room");

  MeshBuilder objects(scene);
  objects.sphere({1.6f, -2.2f, 1.2f}, 0.8f, 24, 48, chrome);
  objects.box({-1.5f, -2.4f, 1.4f}, {0.6f, 0.6f, 0.6f}, plastic);
  objects.box({-1.8f, -2.0f, -1.8f}, {0.5f, 1.0f, 0.5f}, stone);
  objects.sphere({1.2f, -2.5f, -1.6f}, 0.5f, 16, 32, plastic);
  objects.finish("objects");

  scene.probe = glm::vec3(0.0f);
  return scene;
}

}  // namespace prism::scene
