#version 460
// GGX-prefiltered radiance for a rough level of the specular chain by quadrature over
// the environment tiles (see environment_tiles.comp): the lobe is wide against a tile,
// so each tile is one point at its mean direction, and the sum needs no sampling at all
// (no noise, no aliasing, bright small lights land where they are).
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "environment_tiles.glsl"
#include "ggx.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0, std430) readonly buffer Tiles {
  vec4 tiles[];  // (m, spread), (P, solid angle)
};
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;  // this level
layout(push_constant) uniform Push {
  float roughness;
  uint tileCount;
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(target).x);
  if (id.x >= size || id.y >= size) return;
  const vec3 n = cubeTexelDirection(id.z, id.xy, size);
  const float alpha = max(push.roughness * push.roughness, 1e-4);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint i = 0u; i < push.tileCount; ++i) {
    const vec4 direction = tiles[2u * i];
    const float nol = tileClampedCosine(n, direction);
    if (nol <= 0.0) continue;
    const vec3 l = normalize(direction.xyz);
    const float w = ggxDistribution(max(dot(n, normalize(n + l)), 0.0), alpha) * nol;
    const vec4 tile = tiles[2u * i + 1u];
    sum += tile.rgb * w;
    weight += tile.a * w;
  }
  imageStore(target, ivec3(id), vec4(sum / max(weight, 1e-12), 1.0));
}
