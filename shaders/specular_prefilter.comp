#version 460
// GGX-prefiltered radiance for one level of the specular chain (split sum, N = V = R),
// by importance sampling with filtered importance sampling: each sample reads the
// source mip whose texels match the sample's solid angle, so few samples stay smooth
// (the sampler picks the nearest mip: bilinear taps).
//
// With N = V every texel uses the same samples in its own tangent frame, so each work
// group builds the sample table (direction, source lod) once in shared memory, in chunks.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "ggx.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform samplerCube source;  // the environment with its mip chain
layout(set = 0, binding = 1) uniform writeonly image2DArray target;  // this level
#define RADIANCE_STORE_BINDING 2
#include "radiance_store.glsl"
layout(push_constant) uniform Push {
  float roughness;
  uint samples;
  uint filtered;  // 1: filtered importance sampling; 0: plain (always mip 0)
  float lodBias;   // added to the lod that matches a sample's solid angle
} push;

const uint kChunk = 256u;
shared vec4 table[kChunk];  // tangent-space l (z = n.l, 0 when below the horizon), lod

// Sample i of the level in tangent space (n = +z).
vec4 tableEntry(uint i, float alpha, float texelSolidAngle, float maxLod) {
  const vec3 h = importanceSampleGgx(hammersley(i, push.samples), alpha, vec3(0.0, 0.0, 1.0));
  const vec3 l = vec3(2.0 * h.z * h.xy, 2.0 * h.z * h.z - 1.0);
  if (l.z <= 0.0) return vec4(0.0);
  float lod = 0.0;
  if (push.filtered != 0u) {
    // pdf(l) = D (n.h) / (4 v.h) = D / 4 with n = v.
    const float pdf = ggxDistribution(h.z, alpha) * 0.25;
    const float sampleSolidAngle = 1.0 / (float(push.samples) * pdf + 1e-6);
    lod = clamp(0.5 * log2(sampleSolidAngle / texelSolidAngle) + push.lodBias, 0.0, maxLod);
  }
  return vec4(l, lod);
}

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(target).x);
  const bool inside = id.x < size && id.y < size;
  const vec3 n = cubeTexelDirection(id.z, min(id.xy, uvec2(size - 1u)), size);
  const vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  const vec3 tangent = normalize(cross(up, n));
  const vec3 bitangent = cross(n, tangent);

  const float alpha = max(push.roughness * push.roughness, 1e-4);
  const float sourceSize = float(textureSize(source, 0).x);
  const float texelSolidAngle = 4.0 * kGgxPi / (6.0 * sourceSize * sourceSize);
  const float maxLod = float(textureQueryLevels(source)) - 1.0;
  const uint groupSize = gl_WorkGroupSize.x * gl_WorkGroupSize.y;
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint base = 0u; base < push.samples; base += kChunk) {
    const uint count = min(kChunk, push.samples - base);
    for (uint i = gl_LocalInvocationIndex; i < count; i += groupSize) {
      table[i] = tableEntry(base + i, alpha, texelSolidAngle, maxLod);
    }
    barrier();
    for (uint i = 0u; i < count; ++i) {
      const vec4 entry = table[i];
      if (entry.z <= 0.0) continue;
      const vec3 l = tangent * entry.x + bitangent * entry.y + n * entry.z;
      sum += textureLod(source, l, entry.w).rgb * entry.z;
      weight += entry.z;
    }
    barrier();
  }
  if (inside) imageStore(target, ivec3(id), storedRadiance(sum / max(weight, 1e-6)));
}
