#version 460
// Split-sum BRDF LUT: texel (x, y) holds (A, B) for n.v = (x + 0.5) / width and
// roughness = (y + 0.5) / height, so that the specular integral is F0 A + B.
#extension GL_GOOGLE_include_directive : require
#include "ggx.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rg16f) uniform writeonly image2D lut;
layout(push_constant) uniform Push {
  uint samples;
} push;

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(lut);
  if (any(greaterThanEqual(texel, size))) return;
  const float nov = (float(texel.x) + 0.5) / float(size.x);
  const float roughness = (float(texel.y) + 0.5) / float(size.y);
  const float alpha = roughness * roughness;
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
  imageStore(lut, texel, vec4(sum / float(push.samples), 0.0, 0.0));
}
