#version 460
// Capture shading: the material's surface (base colour x texture x procedural pattern x
// volume texture, alpha cut out for MASK and BLEND, normal and bump maps, light map) lit by
// the room's ceiling light plus ambient, plus emissive. The forward pass does full PBR;
// the environment only needs plausible radiance, but it should show the same surfaces.
#extension GL_GOOGLE_include_directive : require
#include "capture_push.glsl"
#define PRISM_SURFACE_PATTERNS
#include "material.glsl"
#include "surface_normal.glsl"

layout(set = 0, binding = 0, std140) uniform MaterialBlock {
  Material material;
};
layout(set = 0, binding = 1) uniform sampler2D baseColorTexture;
layout(set = 0, binding = 2) uniform sampler2D emissiveTexture;
layout(set = 0, binding = 3) uniform sampler2D normalTexture;
layout(set = 0, binding = 4) uniform sampler2D heightTexture;
layout(set = 0, binding = 5) uniform sampler2D lightMapTexture;
layout(set = 0, binding = 6) uniform sampler3D volumeTexture;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 texCoord;
layout(location = 3) in vec4 worldTangent;
layout(location = 5) in vec3 objectPosition;
layout(location = 6) in vec2 texCoord1;
layout(location = 0) out vec4 color;

void main() {
  const Material m = material;
  const vec4 texel = texture(baseColorTexture, transformedUv(texCoord, m.baseTransform, m.rotations.x));
  // Six views cannot sort blended surfaces: MASK and BLEND are both cut out at the cutoff.
  if (m.alpha.w > 0.5 && m.baseColor.a * texel.a < m.alpha.x) discard;
  vec3 base = patternedBase(m, m.baseColor.rgb * texel.rgb, objectPosition, volumeTexture, true, true);
  if (m.params.z > 0.5) {
    const ivec2 cell = ivec2(floor(worldPosition.xz * 2.0));
    base *= ((cell.x + cell.y) & 1) == 0 ? 1.0 : 0.3;
  }
  if (hasTexture(m, kHasLightMap))
    base *= m.lightMap.rgb * texture(lightMapTexture, transformedUv(texCoord1, m.lightMapTransform, m.lightMap.w)).rgb;
  // Bump slope: bumpScale, or for displaced and parallax materials their depth per uv unit.
  const vec2 slope = m.detail.y > 0.0 ? vec2(m.detail.y) : m.displacement.x / worldLengthOfUv(worldPosition, texCoord);
  const vec3 n = tiltedNormal(m, normalize(worldNormal), worldTangent, texCoord, slope, normalTexture, heightTexture);
  const vec3 toLight = normalize(vec3(0.0, 2.9, 0.0) - worldPosition);
  const float diffuse = abs(dot(n, toLight));  // two-sided: capture does not cull
  const vec3 emissive = m.emissive.rgb * texture(emissiveTexture, transformedUv(texCoord, m.emissiveTransform, m.rotations.y)).rgb;
  color = vec4(base * (0.25 + 0.9 * diffuse) + emissive, 1.0);
}
