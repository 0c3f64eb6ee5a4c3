#version 460
// Exposure and a display mapping (common/tonemap.glsl) from the HDR colour target to the
// output: sRGB formats encode on store, UNORM display formats get the curve here
// (kEncodeSrgb), float formats stay linear.
#extension GL_GOOGLE_include_directive : require
#include "tonemap.glsl"

layout(push_constant) uniform TonemapPush {
  float exposureScale;  // 2^EV
  uint mapping;
} push;
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(constant_id = 0) const uint kEncodeSrgb = 0u;

layout(location = 0) in vec2 uv;  // fullscreen.vert's; the texel comes from gl_FragCoord
layout(location = 0) out vec4 color;

vec3 srgbEncoded(vec3 linear) {
  const vec3 clamped = clamp(linear, 0.0, 1.0);
  return mix(clamped * 12.92, 1.055 * pow(clamped, vec3(1.0 / 2.4)) - 0.055, greaterThan(clamped, vec3(0.0031308)));
}

void main() {
  const vec3 radiance = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * push.exposureScale;
  const vec3 mapped = tonemap(push.mapping, radiance);
  color = vec4(kEncodeSrgb != 0u ? srgbEncoded(mapped) : mapped, 1.0);
}
