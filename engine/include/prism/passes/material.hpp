// The material model the forward and capture passes shade (glTF metal/rough with its
// KHR extensions, the classic textbook model, surface detail, procedural and volume
// textures) and the punctual lights, with the functions that pack them into the GPU
// layouts of prism/passes/scene_view.hpp. A host fills Materials from its own material
// system and writes packMaterial's result into its material buffer.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>

#include "prism/image/sun_extraction.hpp"
#include "prism/passes/scene_view.hpp"

namespace prism {

// A texture use: which image and sampler, and its KHR_texture_transform.
struct TextureRef {
  int32_t texture = -1;  // which texture (scene::Scene::textures, or the host's), -1 for none
  glm::vec2 offset{0.0f};
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;
};

// The classic model's coefficients: I = ambient kA base E/pi + sum over lights of
// (kD base max(N.L, 0) + kS max(R.L, 0)^shininess) + kR env(reflect) + kT env(refract).
struct ClassicTerms {
  float ambient = 0.1f;
  float diffuse = 0.6f;
  float specular = 0.3f;
  float shininess = 32.0f;
  float reflection = 0.0f;
  float transmission = 0.0f;
  float whiteMix = 0.0f;  // the refracted colour mixed this much with white
};

// Procedural colour computed in the shader from the object-space position p x scale
// (math/procedural.hpp is the CPU reference): t in [0, 1] picks mix(colorA, colorB, t),
// which multiplies the base colour.
enum class Pattern : uint8_t {
  None,
  Checker,        // 3D checker of unit cells
  ValueNoise,     // lattice values, quintic interpolation
  GradientNoise,  // Perlin-style lattice gradients
  Fbm,            // `octaves` of gradient noise, lacunarity 2, gain 0.5
  Marble,         // sin(6 x + 5 fbm) veins
  Wood,           // fract(3 r + 0.8 fbm): rings around the y axis (r = |xz|), perturbed
};

struct ProceduralTexture {
  Pattern pattern = Pattern::None;
  glm::vec3 colorA{1.0f}, colorB{0.0f};
  float scale = 4.0f;
  uint32_t octaves = 5;
};

// A volume texture use: sampled (trilinear, repeating) at objectPosition x scale + offset;
// it multiplies the base colour.
struct VolumeRef {
  int32_t volume = -1;  // which volume (scene::Scene::volumes, or the host's), -1 for none
  glm::vec3 scale{1.0f};
  glm::vec3 offset{0.0f};
};

struct Material {
  std::string name;
  ShadingModel model = ShadingModel::MetalRough;
  glm::vec4 baseColor{1.0f};
  float metallic = 1.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};  // already times KHR_materials_emissive_strength
  float normalScale = 1.0f;
  float occlusionStrength = 1.0f;
  bool checker = false;  // the default room's floor: a world xz checker
  ProceduralTexture procedural;
  VolumeRef volumeTexture;
  // Light map: baked light on the second uv set (uv1), times lightMapFactor, multiplies
  // the diffuse lighting (image and punctual lights).
  TextureRef lightMapTexture;
  glm::vec3 lightMapFactor{1.0f};
  bool doubleSided = false;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  // Specular map (KHR_materials_specular's specularFactor x specularTexture alpha): a
  // greyscale multiplier on the specular term (the dielectric lobe; the classic kS).
  float specularFactor = 1.0f;
  TextureRef specularTexture;
  // KHR_materials_specular's specularColorFactor x specularColorTexture (rgb, sRGB):
  // tints the dielectric f0.
  glm::vec3 specularColor{1.0f};
  TextureRef specularColorTexture;
  // KHR_materials_ior, _transmission, _volume and _dispersion.
  float ior = 1.5f;
  float transmission = 0.0f;
  TextureRef transmissionTexture;  // red channel x transmission
  float thickness = 0.0f;  // 0: thin-walled; else the object is solid, modelled as a sphere this wide
  TextureRef thicknessTexture;  // green channel x thickness
  glm::vec3 attenuationColor{1.0f};
  float attenuationDistance = 0.0f;  // 0: no absorption (glTF's +infinity)
  float dispersion = 0.0f;           // 20 / Abbe number
  ClassicTerms classic;
  TextureRef baseColorTexture, metallicRoughnessTexture, normalTexture, occlusionTexture, emissiveTexture;
  // Bump mapping (Blinn): the shading normal tilts with the height map's gradient, as if
  // the surface rose bumpScale x height (red channel) along its normal, per uv unit. A
  // normal texture, when there is one, wins.
  TextureRef heightTexture;
  float bumpScale = 0.0f;
  // Displacement: position += normal (displacementScale x height + displacementBias), in
  // world units; the shading normal follows the displaced surface.
  Displacement displacement = Displacement::None;
  float displacementScale = 0.0f;
  float displacementBias = 0.0f;
  float displacementEdgePixels = 8.0f;  // tessellation: target edge length on screen
  Parallax parallax = Parallax::None;   // needs heightTexture; depth is displacementScale
  // Parallax occlusion and relief: punctual lights are shadowed by the height field
  // (a march from the hit point toward each light).
  bool parallaxShadows = false;
};

// KHR_lights_punctual, in world space. Intensity: candela for point and spot lights, lux
// for directional ones.
enum class LightType : uint8_t { Directional, Point, Spot };

struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // where the light shines (directional, spot)
  float range = 0.0f;                      // 0: unlimited
  float innerConeAngle = 0.0f;
  float outerConeAngle = 0.7853982f;
  // Directional: the angular radius of its disc (a sun, radians); its specular highlight
  // is that disc's, not a point's (shaders/common/lights.glsl). 0: a point.
  float angularRadius = 0.0f;
};

// The GPU layouts. packMaterial writes the texture transforms and which textures are
// present (TextureRef::texture >= 0); the texture images themselves are bound through
// MaterialTextures.
GpuMaterial packMaterial(const Material& material);
// What draw recording needs to know of it on the CPU.
MaterialInfo materialInfo(const Material& material);
GpuLight packLight(const Light& light);
// The sun extractSun found, as the directional light that replaces it.
Light lightFromSun(const SunLight& sun);
// World and normal matrix of a draw.
GpuDrawTransform drawTransform(const glm::mat4& world);

}  // namespace prism
