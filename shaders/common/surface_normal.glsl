// Normal and bump mapping, shared by the forward and capture shaders.
#ifndef PRISM_SURFACE_NORMAL_GLSL
#define PRISM_SURFACE_NORMAL_GLSL

#include "material.glsl"

// `geometric` tilted by the normal map (tangent space: x along +u, y along the bitangent
// w (N x T), xy scaled by normalScale) or, without one, by the height map's gradient
// (Blinn's bump mapping): tangent-space (-slope.x dh/du, -slope.y dh/dv, 1). Neither map:
// `geometric` itself.
vec3 tiltedNormal(Material m, vec3 geometric, vec4 tangent, vec2 uv, vec2 slope, sampler2D normalTexture,
                  sampler2D heightTexture) {
  const bool normalMap = hasTexture(m, kHasNormal), bumpMap = hasTexture(m, kHasHeight);
  if (!normalMap && !bumpMap) return geometric;
  const vec3 t = normalize(tangent.xyz - geometric * dot(geometric, tangent.xyz));
  const vec3 b = tangent.w * cross(geometric, t);
  vec3 local;
  if (normalMap) {
    local = texture(normalTexture, transformedUv(uv, m.normalTransform, m.detail.z)).xyz * 2.0 - 1.0;
    local.xy *= m.detail.x;
  } else {
    // Central differences one texel apart; the texture transform's scale carries into d/du.
    const vec2 at = transformedUv(uv, m.heightTransform, m.detail.w);
    const vec2 texel = 1.0 / vec2(textureSize(heightTexture, 0));
    const float dhdu = (texture(heightTexture, at + vec2(texel.x, 0)).r - texture(heightTexture, at - vec2(texel.x, 0)).r) /
                       (2.0 * texel.x) * m.heightTransform.z;
    const float dhdv = (texture(heightTexture, at + vec2(0, texel.y)).r - texture(heightTexture, at - vec2(0, texel.y)).r) /
                       (2.0 * texel.y) * m.heightTransform.w;
    local = vec3(-slope.x * dhdu, -slope.y * dhdv, 1.0);
  }
  return normalize(mat3(t, b, geometric) * local);
}

// The world length of one uv unit along dP/du and dP/dv, from screen derivatives (1 where
// the uv mapping is degenerate).
vec2 worldLengthOfUv(vec3 position, vec2 uv) {
  const vec3 dp1 = dFdx(position), dp2 = dFdy(position);
  const vec2 du1 = dFdx(uv), du2 = dFdy(uv);
  const float det = du1.x * du2.y - du2.x * du1.y;
  if (abs(det) <= 1e-20) return vec2(1.0);
  const vec3 pu = (dp1 * du2.y - dp2 * du1.y) / det, pv = (dp2 * du1.x - dp1 * du2.x) / det;
  return max(vec2(length(pu), length(pv)), vec2(1e-12));
}

#endif
