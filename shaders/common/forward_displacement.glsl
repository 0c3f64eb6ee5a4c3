// Displacement along the normal by the height map (material.glsl's displacement: scale,
// bias): shared by the vertex-displacement and tessellation-evaluation shaders.
#ifndef PRISM_FORWARD_DISPLACEMENT_GLSL
#define PRISM_FORWARD_DISPLACEMENT_GLSL

vec3 displaced(Material m, sampler2D heightMap, vec3 position, vec3 normal, vec2 uv) {
  float height = 1.0;  // no height map: a constant displacement of scale + bias
  if (hasTexture(m, kHasHeight)) height = textureLod(heightMap, transformedUv(uv, m.heightTransform, m.detail.w), 0.0).r;
  return position + normalize(normal) * (m.displacement.x * height + m.displacement.y);
}

// scale / |dP/du|, scale / |dP/dv| over the triangle (p, uv): how far the normal tilts per
// unit of height gradient once the surface is displaced by scale x height.
vec2 displacementSlope(Material m, vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2) {
  const vec3 e1 = p1 - p0, e2 = p2 - p0;
  const vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float area = d1.x * d2.y - d2.x * d1.y;
  if (abs(area) < 1e-20) return vec2(0.0);
  const vec3 pu = (e1 * d2.y - e2 * d1.y) / area, pv = (e2 * d1.x - e1 * d2.x) / area;
  return m.displacement.x / max(vec2(length(pu), length(pv)), vec2(1e-12));
}

#endif
