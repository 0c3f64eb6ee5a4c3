#version 460
// Irradiance cube, step 2: each output texel with normal n sums the tiles of step 1,
// E(n) = sum P tileClampedCosine(n, tile) (environment_tiles.glsl).
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "environment_tiles.glsl"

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
    sum += tiles[2u * i + 1u].rgb * tileClampedCosine(n, tiles[2u * i]);
  }
  imageStore(irradiance, ivec3(id), vec4(sum, 1.0));
}
