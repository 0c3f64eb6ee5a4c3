#version 460
// SH9 projection, step 1: each 8x8 block of one face sums L Y_lm dOmega over its texels
// in shared memory and writes one partial (9 RGB coefficients) for the block.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "sh9.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray cube;  // mip 0, six layers
layout(set = 0, binding = 1, std430) writeonly buffer Partials {
  vec4 partials[];  // 9 per block
};

shared vec3 sums[64][9];

void main() {
  const uint size = uint(textureSize(cube, 0).x);
  const uvec3 id = gl_GlobalInvocationID;
  const uint local = gl_LocalInvocationIndex;
  float basis[9];
  for (int i = 0; i < 9; ++i) sums[local][i] = vec3(0.0);
  if (id.x < size && id.y < size) {
    const vec3 d = cubeTexelDirection(id.z, id.xy, size);
    shBasis(d, basis);
    const vec3 radiance = texelFetch(cube, ivec3(id), 0).rgb * cubeTexelSolidAngle(id.xy, size);
    for (int i = 0; i < 9; ++i) sums[local][i] = radiance * basis[i];
  }
  barrier();
  for (uint stride = 32u; stride > 0u; stride >>= 1u) {
    if (local < stride) {
      for (int i = 0; i < 9; ++i) sums[local][i] += sums[local + stride][i];
    }
    barrier();
  }
  if (local == 0u) {
    const uvec3 groups = gl_NumWorkGroups;
    const uint block = (gl_WorkGroupID.z * groups.y + gl_WorkGroupID.y) * groups.x + gl_WorkGroupID.x;
    for (int i = 0; i < 9; ++i) partials[block * 9u + uint(i)] = vec4(sums[0][i], 0.0);
  }
}
