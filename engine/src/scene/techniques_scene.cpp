#include "prism/scene/techniques_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

#include "image/normal_from_height.hpp"
#include "math/procedural.hpp"
#include "scene/mesh_builder.hpp"
#include "scene/volume_texture.hpp"

namespace prism::scene {
namespace {

constexpr float kRadius = 0.4f;
constexpr float kCameraDistance = 8.0f;

glm::vec3 cellCentre(uint32_t column, uint32_t row) {
  return {float(column) - 2.0f, 1.5f - float(row), 0.0f};
}

Material plastic(const std::string& name, const glm::vec3& color = {0.8f, 0.1f, 0.06f}) {
  Material m;
  m.name = name;
  m.baseColor = glm::vec4(color, 1.0f);
  m.metallic = 0.0f;
  m.roughness = 0.35f;
  return m;
}

Material patterned(const std::string& name, const ProceduralTexture& procedural) {
  Material m = plastic(name, glm::vec3(1.0f));
  m.roughness = 0.45f;
  m.procedural = procedural;
  return m;
}

// Leaves for the bush: soft-edged discs (hashed positions) packed into a dome over the
// bottom of the texture; alpha 0 between them.
ImageRgba32f leafTexture(uint32_t size) {
  ImageRgba32f image = ImageRgba32f::filled(size, size, 0.1f, 0.35f, 0.08f, 0.0f);
  for (uint32_t leaf = 0; leaf < 90; ++leaf) {
    const uint32_t h = math::latticeHash(int32_t(leaf), 7, 11);
    const float angle = float(h & 0xffff) / 65535.0f * 3.14159f, reach = float(h >> 16) / 65535.0f;
    const glm::vec2 centre(0.5f + 0.42f * std::sqrt(reach) * std::cos(angle),
                           0.95f - 0.8f * std::sqrt(reach) * std::sin(angle));
    const float radius = 0.05f + 0.03f * float((h >> 8) & 0xff) / 255.0f;
    const float shade = 0.6f + 0.4f * float(h & 0xff) / 255.0f;
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        const glm::vec2 p((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
        const float coverage =
            std::clamp((radius - glm::length(p - centre)) * float(size) * 0.5f, 0.0f, 1.0f);
        float* texel = image.at(x, y);
        if (coverage > texel[3]) {
          texel[0] = 0.12f * shade;
          texel[1] = 0.5f * shade;
          texel[2] = 0.1f * shade;
          texel[3] = coverage;
        }
      }
    }
  }
  return image;
}

// Baked light with a window's stripes falling across it (uv1 = uv on the sphere).
ImageRgba32f lightMapTexture(uint32_t size) {
  ImageRgba32f image = ImageRgba32f::filled(size, size, 1, 1, 1);
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      const float u = (float(x) + 0.5f) / float(size);
      const float stripe = 0.5f + 0.5f * std::cos(u * 6.2831853f * 6.0f);
      float* texel = image.at(x, y);
      texel[0] = 0.25f + 1.1f * stripe;
      texel[1] = 0.25f + 1.0f * stripe;
      texel[2] = 0.3f + 0.7f * stripe;
    }
  }
  return image;
}

// Alpha for the specular map (stripes) and the mask (round holes).
ImageRgba32f alphaPattern(uint32_t size, bool holes) {
  ImageRgba32f image = ImageRgba32f::filled(size, size, 1, 1, 1, 1);
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      const float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
      if (holes) {
        const glm::vec2 cell(std::fmod(u * 8.0f, 1.0f) - 0.5f, std::fmod(v * 4.0f, 1.0f) - 0.5f);
        image.at(x, y)[3] = glm::length(cell) < 0.3f ? 0.0f : 1.0f;
      } else {
        image.at(x, y)[3] = std::fmod(v * 8.0f, 1.0f) < 0.5f ? 1.0f : 0.0f;
      }
    }
  }
  return image;
}

}  // namespace

ImageRgba32f raisedTiles(uint32_t size, uint32_t cellsU, uint32_t cellsV) {
  ImageRgba32f height = ImageRgba32f::filled(size, size, 0, 0, 0, 1);
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      const float u = std::fmod(float(x) / float(size) * float(cellsU), 1.0f);
      const float v = std::fmod(float(y) / float(size) * float(cellsV), 1.0f);
      const float edge = std::min({u, 1.0f - u, v, 1.0f - v});
      height.at(x, y)[0] = std::clamp(edge * 8.0f, 0.0f, 1.0f);
    }
  }
  return height;
}

const std::vector<TechniquePanel>& techniquePanels() {
  static const std::vector<TechniquePanel> panels = [] {
    const char* names[kTechniqueRows][kTechniqueColumns] = {
        {"bump", "normal_map", "tessellation", "vertex_displacement", "parallax_offset"},
        {"parallax_occlusion_shadowed", "relief", "light_map", "specular_map", "alpha_mask"},
        {"alpha_blend_bush", "volume_marble", "volume_wood", "volume_slice", "checker"},
        {"value_noise", "gradient_noise", "fbm", "marble", "wood"}};
    std::vector<TechniquePanel> list;
    for (uint32_t r = 0; r < kTechniqueRows; ++r) {
      for (uint32_t c = 0; c < kTechniqueColumns; ++c) list.push_back({names[r][c], c, r});
    }
    return list;
  }();
  return panels;
}

Scene techniquesScene() {
  Scene scene;
  enum : int32_t { kTiles, kTilesNormal, kLightMap, kStripes, kHoles, kLeaves };  // texture = image index
  scene.images = {raisedTiles(128, 8, 4), normalMapFromHeight(raisedTiles(128, 8, 4), 0.02f),
                  lightMapTexture(64),    alphaPattern(64, false),
                  alphaPattern(64, true), leafTexture(128)};
  for (uint32_t i = 0; i < scene.images.size(); ++i) scene.textures.push_back(Texture{i});
  scene.textures[kLeaves].wrapU = scene.textures[kLeaves].wrapV = Wrap::ClampToEdge;
  const ProceduralTexture marble{Pattern::Marble, {0.95f, 0.94f, 0.9f}, {0.25f, 0.3f, 0.4f}, 3.0f, 5};
  const ProceduralTexture wood{Pattern::Wood, {0.75f, 0.5f, 0.28f}, {0.4f, 0.22f, 0.1f}, 5.0f, 4};
  // Blocks of marble and wood in [0, 1)^3 texture space; a sphere of radius 0.4 spans 0.1..0.9.
  // The wood block's ring axis runs along one of its edges.
  scene.volumes = {bakeVolume(marble, 32),
                   bakeVolume({Pattern::Wood, wood.colorA, wood.colorB, 2.5f, 4}, 32)};
  const VolumeRef marbleBlock{0, glm::vec3(1.0f), glm::vec3(0.5f)},
      woodBlock{1, glm::vec3(1.0f), glm::vec3(0.5f)};

  std::vector<Material> materials;
  auto add = [&](Material m) { materials.push_back(std::move(m)); };
  {  // row 0
    Material bump = plastic("bump");
    bump.heightTexture.texture = kTiles;
    bump.bumpScale = 0.02f;
    Material normal = plastic("normal_map");
    normal.normalTexture.texture = kTilesNormal;
    Material tessellated = plastic("tessellation"), vertex = plastic("vertex_displacement"),
             offset = plastic("parallax_offset");
    for (Material* m : {&tessellated, &vertex, &offset}) {
      m->heightTexture.texture = kTiles;
      m->displacementScale = 0.04f;
    }
    tessellated.displacement = Displacement::Tessellation;
    vertex.displacement = Displacement::Vertex;
    offset.parallax = Parallax::Offset;
    for (Material* m : {&bump, &normal, &tessellated, &vertex, &offset}) add(*m);
  }
  {  // row 1
    Material occlusion = plastic("parallax_occlusion_shadowed"), relief = plastic("relief");
    for (Material* m : {&occlusion, &relief}) {
      m->heightTexture.texture = kTiles;
      m->displacementScale = 0.05f;
    }
    occlusion.parallax = Parallax::Occlusion;
    occlusion.parallaxShadows = true;
    occlusion.displacementScale = 0.1f;  // deep enough for the shadows to show
    relief.parallax = Parallax::Relief;
    Material lightMap = plastic("light_map", glm::vec3(0.8f));
    lightMap.roughness = 0.8f;
    lightMap.lightMapTexture.texture = kLightMap;
    Material specular = plastic("specular_map", {0.1f, 0.2f, 0.6f});
    specular.roughness = 0.15f;
    specular.specularTexture.texture = kStripes;
    Material mask = plastic("alpha_mask", {0.9f, 0.7f, 0.2f});
    mask.baseColorTexture.texture = kHoles;
    mask.alphaMode = AlphaMode::Mask;
    mask.doubleSided = true;
    for (Material* m : {&occlusion, &relief, &lightMap, &specular, &mask}) add(*m);
  }
  {  // row 2
    Material bush = plastic("alpha_blend_bush", glm::vec3(1.0f));
    bush.roughness = 0.9f;
    bush.baseColorTexture.texture = kLeaves;
    bush.alphaMode = AlphaMode::Blend;
    bush.doubleSided = true;
    Material marbleSphere = plastic("volume_marble", glm::vec3(1.0f)),
             woodSphere = plastic("volume_wood", glm::vec3(1.0f));
    marbleSphere.roughness = 0.2f;
    marbleSphere.volumeTexture = marbleBlock;
    woodSphere.roughness = 0.5f;
    woodSphere.volumeTexture = woodBlock;
    Material slice = marbleSphere;
    slice.name = "volume_slice";
    slice.doubleSided = true;
    for (Material* m : {&bush, &marbleSphere, &woodSphere, &slice}) add(*m);
    add(patterned("checker", {Pattern::Checker, glm::vec3(0.9f), glm::vec3(0.08f), 5.0f, 1}));
  }
  // row 3
  add(patterned("value_noise", {Pattern::ValueNoise, glm::vec3(0.95f), glm::vec3(0.05f), 8.0f, 1}));
  add(patterned("gradient_noise",
                {Pattern::GradientNoise, {0.95f, 0.8f, 0.3f}, {0.1f, 0.2f, 0.5f}, 6.0f, 1}));
  add(patterned("fbm", {Pattern::Fbm, {0.9f, 0.9f, 0.95f}, {0.15f, 0.3f, 0.6f}, 4.0f, 6}));
  add(patterned("marble", marble));
  add(patterned("wood", wood));
  scene.materials = materials;

  for (const TechniquePanel& panel : techniquePanels()) {
    // Each panel wears the material of its own name.
    const auto i = uint32_t(std::find_if(materials.begin(), materials.end(),
                                         [&](const Material& m) { return m.name == panel.name; }) -
                            materials.begin());
    const glm::mat4 world = glm::translate(glm::mat4(1.0f), cellCentre(panel.column, panel.row));
    MeshBuilder builder(scene);
    if (panel.name == "alpha_blend_bush") {
      // Two crossed quads, each split at the crossing line: four half-quads that sort
      // correctly back to front (two whole quads intersect, and no order is right).
      const float h = 0.45f;
      const glm::vec3 up(0.0f, 2.0f * h, 0.0f);
      const glm::vec3 halves[4][2] = {{{-h, -h, 0}, {h, 0, 0}},
                                      {{0, -h, 0}, {h, 0, 0}},
                                      {{0, -h, -h}, {0, 0, h}},
                                      {{0, -h, 0}, {0, 0, h}}};
      const glm::mat4 turned = glm::rotate(world, 0.6f, glm::vec3(0, 1, 0));
      for (uint32_t k = 0; k < 4; ++k) {
        builder.quad(halves[k][0], halves[k][1], up, i);
        // Each half covers its half of the leaf texture.
        for (size_t v = scene.vertices.size() - 4; v < scene.vertices.size(); ++v) {
          scene.vertices[v].uv.x = 0.5f * (float(k % 2) + scene.vertices[v].uv.x);
          scene.vertices[v].uv.y = 1.0f - scene.vertices[v].uv.y;
        }
        builder.finish("alpha_blend_bush_half" + std::to_string(k), turned);
      }
      continue;
    }
    if (panel.name == "volume_slice") {
      // A square cut through the marble block, turned to show it is a slice, not a decal.
      builder.quad({-0.4f, -0.4f, 0.0f}, {0.8f, 0.0f, 0.0f}, {0.0f, 0.8f, 0.0f}, i);
      builder.finish(panel.name, glm::rotate(world, 0.5f, glm::normalize(glm::vec3(1, 1, 0))));
      continue;
    }
    const uint32_t rings =
        panel.name == "vertex_displacement" ? 96 : 16;  // the vertex path needs its own dense mesh
    builder.sphere(glm::vec3(0.0f), kRadius, rings, 2 * rings, i);
    builder.finish(panel.name, world);
  }

  Light key;
  key.name = "key";
  key.type = LightType::Directional;
  key.direction = glm::normalize(glm::vec3(1.0f, -0.6f, -0.7f));
  key.intensity = 2.5f;
  scene.lights.push_back(key);
  Camera camera;
  camera.name = "techniques";
  camera.world = glm::inverse(
      glm::lookAtRH(glm::vec3(0.0f, 0.0f, kCameraDistance), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
  camera.yfov = 2.0f * std::atan(2.0f / kCameraDistance);  // 4 cells high at the grid's plane
  camera.znear = 0.1f;
  camera.zfar = 50.0f;
  scene.cameras.push_back(camera);
  scene.probe = glm::vec3(0.0f, 0.0f, 2.0f);
  return scene;
}

}  // namespace prism::scene
