// Displacement along the normal by the height map (material.glsl's displacement: scale,
// bias): shared by the vertex-displacement and tessellation-evaluation shaders.
#ifndef PRISM_FORWARD_DISPLACEMENT_GLSL
#define PRISM_FORWARD_DISPLACEMENT_GLSL

vec3 displaced(Material m, sampler2D heightMap, vec3 position, vec3 normal, vec2 uv) {
  float height = 1.0;  // no height map: a constant displacement of scale + bias
  if (hasTexture(m, kHasHeight)) height = textureLod(heightMap, transformedUv(uv, m.heightTransform, m.detail.w), 0.0).r;
  return position + normalize(normal) * (m.displacement.x * height + m.displacement.y);
}

#endif
