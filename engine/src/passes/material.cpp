#include "prism/passes/material.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace prism {
namespace {

glm::vec4 offsetScale(const TextureRef& ref) { return {ref.offset, ref.scale}; }

// shaders/common/material.glsl's kHas* bits.
uint32_t textureBits(const Material& m) {
  return (m.baseColorTexture.texture >= 0 ? 1u : 0u) | (m.metallicRoughnessTexture.texture >= 0 ? 2u : 0u) |
         (m.occlusionTexture.texture >= 0 ? 4u : 0u) | (m.emissiveTexture.texture >= 0 ? 8u : 0u) |
         (m.normalTexture.texture >= 0 ? 16u : 0u) | (m.heightTexture.texture >= 0 ? 32u : 0u) |
         (m.specularTexture.texture >= 0 ? 64u : 0u) | (m.lightMapTexture.texture >= 0 ? 128u : 0u) |
         (m.volumeTexture.volume >= 0 ? 256u : 0u) | (m.specularColorTexture.texture >= 0 ? 512u : 0u) |
         (m.transmissionTexture.texture >= 0 ? 1024u : 0u) | (m.thicknessTexture.texture >= 0 ? 2048u : 0u);
}

}  // namespace

GpuMaterial packMaterial(const Material& m) {
  const ClassicTerms& c = m.classic;
  return {m.baseColor,
          glm::vec4(m.emissive, m.occlusionStrength),
          glm::vec4(m.metallic, m.roughness, m.checker ? 1.0f : 0.0f, float(m.model)),
          offsetScale(m.baseColorTexture),
          offsetScale(m.emissiveTexture),
          offsetScale(m.metallicRoughnessTexture),
          offsetScale(m.occlusionTexture),
          glm::vec4(m.baseColorTexture.rotation, m.emissiveTexture.rotation,
                    m.metallicRoughnessTexture.rotation, m.occlusionTexture.rotation),
          glm::vec4(m.transmission, m.ior, m.thickness, m.dispersion),
          glm::vec4(m.attenuationColor, m.attenuationDistance),
          glm::vec4(c.ambient, c.diffuse, c.specular, c.shininess),
          glm::vec4(c.reflection, c.transmission, c.whiteMix, float(textureBits(m))),
          offsetScale(m.normalTexture),
          offsetScale(m.heightTexture),
          glm::vec4(m.normalScale, m.bumpScale, m.normalTexture.rotation, m.heightTexture.rotation),
          glm::vec4(m.displacementScale, m.displacementBias, m.displacementEdgePixels, float(m.displacement)),
          glm::vec4(m.alphaCutoff, m.specularFactor, m.specularTexture.rotation, float(m.alphaMode)),
          offsetScale(m.specularTexture),
          glm::vec4(m.procedural.colorA, m.procedural.scale),
          glm::vec4(m.procedural.colorB, float(m.procedural.octaves)),
          glm::vec4(m.volumeTexture.scale, float(m.procedural.pattern)),
          glm::vec4(m.volumeTexture.offset, m.parallaxShadows ? 1.0f : 0.0f),
          offsetScale(m.lightMapTexture),
          glm::vec4(m.lightMapFactor, m.lightMapTexture.rotation),
          glm::vec4(m.specularColor, m.specularColorTexture.rotation),
          offsetScale(m.specularColorTexture),
          offsetScale(m.transmissionTexture),
          offsetScale(m.thicknessTexture),
          glm::vec4(m.transmissionTexture.rotation, m.thicknessTexture.rotation, 0.0f, 0.0f)};
}

// KHR_lights_punctual's spot falloff: smoothstep-like (cd * scale + offset)^2 over the
// cosine of the angle to the axis.
GpuLight packLight(const Light& light) {
  const float cosOuter = std::cos(light.outerConeAngle);
  const float scale = 1.0f / std::max(1e-4f, std::cos(light.innerConeAngle) - cosOuter);
  return {glm::vec4(light.position, float(light.type)),
          glm::vec4(glm::normalize(light.direction), light.range),
          glm::vec4(light.color * light.intensity, 0.0f),
          glm::vec4(scale, -cosOuter * scale,
                    light.type == LightType::Directional ? light.angularRadius : 0.0f, 0.0f)};
}

Light lightFromSun(const SunLight& sun) {
  Light light;
  light.name = "sun";
  light.type = LightType::Directional;
  light.color = sun.color;
  light.intensity = sun.intensity;
  light.direction = -sun.direction;
  light.angularRadius = sun.angularRadius;
  return light;
}

MaterialInfo materialInfo(const Material& m) {
  const bool parallax = m.heightTexture.texture >= 0 && m.parallax != Parallax::None;
  return {m.model,
          m.transmission > 0.0f,
          m.doubleSided,
          m.displacement,
          m.normalTexture.texture >= 0 || m.heightTexture.texture >= 0,
          parallax ? m.parallax : Parallax::None,
          m.alphaMode,
          (m.procedural.pattern != Pattern::None ? 1u : 0u) | (m.volumeTexture.volume >= 0 ? 2u : 0u) |
              (m.lightMapTexture.texture >= 0 ? 4u : 0u) | (m.specularColorTexture.texture >= 0 ? 8u : 0u) |
              (m.transmissionTexture.texture >= 0 || m.thicknessTexture.texture >= 0 ? 16u : 0u),
          m.transmission > 0.0f && m.dispersion > 0.0f,
          m.transmission > 0.0f && m.thickness == 0.0f,
          textureBits(m)};
}

GpuDrawTransform drawTransform(const glm::mat4& world) {
  glm::mat4 normal(glm::transpose(glm::inverse(glm::mat3(world))));
  normal[3][3] = glm::determinant(glm::mat3(world)) < 0.0f ? -1.0f : 1.0f;  // mirrored: flip w
  return {world, normal};
}

}  // namespace prism
