#version 460
// Split-sum BRDF LUT: texel (x, y) holds (A, B) for n.v = (x + 0.5) / width and
// roughness = (y + 0.5) / height, so that the specular integral is F0 A + B.
//
// One work group a row also writes the row's average albedo for F0 = 1,
// E_avg = 2 integral of (A + B) mu dmu (midpoint over the row, in float before the LUT
// is rounded to half): the multi-scatter (Kulla-Conty) energy term.
#extension GL_GOOGLE_include_directive : require
#include "ggx.glsl"

layout(local_size_x = 64, local_size_y = 1) in;
layout(set = 0, binding = 0, rg16f) uniform writeonly image2D lut;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D averageAlbedo;  // height x 1
layout(push_constant) uniform Push {
  uint samples;
} push;

shared float rowSum[gl_WorkGroupSize.x];

vec2 integrate(float nov, float alpha) {
  const vec3 v = vec3(sqrt(max(0.0, 1.0 - nov * nov)), 0.0, nov);
  vec2 sum = vec2(0.0);
  for (uint i = 0u; i < push.samples; ++i) {
    const vec3 h = importanceSampleGgx(hammersley(i, push.samples), alpha, vec3(0, 0, 1));
    const vec3 l = 2.0 * dot(v, h) * h - v;
    if (l.z <= 0.0) continue;
    const float noh = max(h.z, 0.0), voh = max(dot(v, h), 0.0);
    const float weight = smithGgxCorrelatedVisibility(nov, l.z, alpha) * 4.0 * voh * l.z / noh;
    const float fresnel = pow(1.0 - voh, 5.0);
    sum += vec2((1.0 - fresnel) * weight, fresnel * weight);
  }
  return sum / float(push.samples);
}

void main() {
  const ivec2 size = imageSize(lut);
  const int row = int(gl_WorkGroupID.y);
  const float roughness = (float(row) + 0.5) / float(size.y);
  const float alpha = roughness * roughness;
  float albedo = 0.0;  // this invocation's part of sum (A + B) mu
  for (int x = int(gl_LocalInvocationID.x); x < size.x; x += int(gl_WorkGroupSize.x)) {
    const float nov = (float(x) + 0.5) / float(size.x);
    const vec2 ab = integrate(nov, alpha);
    imageStore(lut, ivec2(x, row), vec4(ab, 0.0, 0.0));
    albedo += (ab.x + ab.y) * nov;
  }
  rowSum[gl_LocalInvocationID.x] = albedo;
  barrier();
  for (uint stride = gl_WorkGroupSize.x / 2u; stride > 0u; stride /= 2u) {
    if (gl_LocalInvocationID.x < stride) rowSum[gl_LocalInvocationID.x] += rowSum[gl_LocalInvocationID.x + stride];
    barrier();
  }
  if (gl_LocalInvocationID.x == 0u) imageStore(averageAlbedo, ivec2(row, 0), vec4(2.0 * rowSum[0] / float(size.x)));
}
