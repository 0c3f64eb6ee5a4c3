#version 460
// GGX-prefiltered radiance for one level of the specular chain (split sum, N = V = R),
// by importance sampling with filtered importance sampling: each sample reads the
// source mip whose texels match the sample's solid angle, so few samples stay smooth.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "ggx.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform samplerCube source;  // the environment with its mip chain
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;  // this level
layout(push_constant) uniform Push {
  float roughness;
  uint samples;
  uint filtered;  // 1: filtered importance sampling; 0: plain (always mip 0)
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(target).x);
  if (id.x >= size || id.y >= size) return;
  const vec3 n = cubeTexelDirection(id.z, id.xy, size);
  const float alpha = max(push.roughness * push.roughness, 1e-4);
  const float sourceSize = float(textureSize(source, 0).x);
  const float texelSolidAngle = 4.0 * kGgxPi / (6.0 * sourceSize * sourceSize);
  // Stop at 8x8 faces: lower mips blur across face edges (lavapipe filters them per face).
  const float maxLod = max(0.0, float(textureQueryLevels(source)) - 4.0);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint i = 0u; i < push.samples; ++i) {
    const vec3 h = importanceSampleGgx(hammersley(i, push.samples), alpha, n);
    const float noh = max(dot(n, h), 0.0);
    const vec3 l = 2.0 * noh * h - n;
    const float nol = dot(n, l);
    if (nol <= 0.0) continue;
    float lod = 0.0;
    if (push.filtered != 0u) {
      // pdf(l) = D (n.h) / (4 v.h) = D / 4 with n = v.
      const float pdf = ggxDistribution(noh, alpha) * 0.25;
      const float sampleSolidAngle = 1.0 / (float(push.samples) * pdf + 1e-6);
      lod = clamp(0.5 * log2(sampleSolidAngle / texelSolidAngle) + 1.0, 0.0, maxLod);
    }
    sum += textureLod(source, l, lod).rgb * nol;
    weight += nol;
  }
  imageStore(target, ivec3(id), vec4(sum / max(weight, 1e-6), 1.0));
}
