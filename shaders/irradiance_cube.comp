#version 460
// Irradiance cube, step 2: each output texel with normal n sums the tiles of step 1,
// E(n) = sum P clampedCosine(n.m). Above the horizon the tile term is exact (n.m is the
// tile's mean cosine); across it, n.d is taken as uniform over [c - r, c + r] with the
// tile's spread r, whose clamped mean is (c + r)^2 / 4r.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0, std430) readonly buffer Tiles {
  vec4 tiles[];
};
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray irradiance;
layout(push_constant) uniform Push {
  uint tileCount;
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(irradiance).x);
  if (id.x >= size || id.y >= size) return;
  const vec3 n = cubeTexelDirection(id.z, id.xy, size);
  vec3 sum = vec3(0.0);
  for (uint i = 0u; i < push.tileCount; ++i) {
    const vec4 direction = tiles[2u * i];
    const float c = dot(n, direction.xyz);
    const float r = max(direction.w, 1e-6);
    const float t = max(c + r, 0.0);
    sum += tiles[2u * i + 1u].rgb * (c >= r ? c : t * t / (4.0 * r));
  }
  imageStore(irradiance, ivec3(id), vec4(sum, 1.0));
}
