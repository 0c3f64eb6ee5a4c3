#version 460
// SH9 projection, step 1: each work group sums L Y_lm dOmega over a 32x32 block of one
// face (each invocation a 4x4 patch, then a shared-memory tree) and writes one partial
// (9 RGB coefficients) for the block. Few groups and barriers: lavapipe pays per barrier.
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
  const uint local = gl_LocalInvocationIndex;
  const uvec2 corner = gl_WorkGroupID.xy * 32u + gl_LocalInvocationID.xy * 4u;
  const uint face = gl_WorkGroupID.z;
  float basis[9];
  vec3 sum[9];
  for (int i = 0; i < 9; ++i) sum[i] = vec3(0.0);
  for (uint y = corner.y; y < min(size, corner.y + 4u); ++y) {
    for (uint x = corner.x; x < min(size, corner.x + 4u); ++x) {
      shBasis(cubeTexelDirection(face, uvec2(x, y), size), basis);
      const vec3 radiance = texelFetch(cube, ivec3(x, y, face), 0).rgb * cubeTexelSolidAngle(uvec2(x, y), size);
      for (int i = 0; i < 9; ++i) sum[i] += radiance * basis[i];
    }
  }
  for (int i = 0; i < 9; ++i) sums[local][i] = sum[i];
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
