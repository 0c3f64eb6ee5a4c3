#version 460
// Capture shading: base colour (factor x texture, or the procedural checker) lit by the
// room's ceiling light plus ambient, plus emissive. The forward pass does full PBR; the
// environment only needs plausible radiance.
#extension GL_GOOGLE_include_directive : require
#include "capture_push.glsl"
#include "material.glsl"

layout(set = 0, binding = 0, std140) uniform MaterialBlock {
  Material material;
};
layout(set = 0, binding = 1) uniform sampler2D baseColorTexture;
layout(set = 0, binding = 2) uniform sampler2D emissiveTexture;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 texCoord;
layout(location = 0) out vec4 color;

void main() {
  const Material m = material;
  vec3 base = m.baseColor.rgb * texture(baseColorTexture, transformedUv(texCoord, m.baseTransform, m.rotations.x)).rgb;
  if (m.params.z > 0.5) {
    const ivec2 cell = ivec2(floor(worldPosition.xz * 2.0));
    base *= ((cell.x + cell.y) & 1) == 0 ? 1.0 : 0.3;
  }
  const vec3 n = normalize(worldNormal);
  const vec3 toLight = normalize(vec3(0.0, 2.9, 0.0) - worldPosition);
  const float diffuse = abs(dot(n, toLight));  // two-sided: capture does not cull
  const vec3 emissive = m.emissive.rgb * texture(emissiveTexture, transformedUv(texCoord, m.emissiveTransform, m.rotations.y)).rgb;
  color = vec4(base * (0.25 + 0.9 * diffuse) + emissive, 1.0);
}
