#version 460
// Exposure and a display mapping (common/tonemap.glsl) from the HDR colour target to the
// output; an sRGB output format encodes on store.
#extension GL_GOOGLE_include_directive : require
#include "tonemap.glsl"

layout(push_constant) uniform TonemapPush {
  float exposureScale;  // 2^EV
  uint mapping;
} push;
layout(set = 0, binding = 0) uniform sampler2D hdr;

layout(location = 0) in vec2 uv;  // fullscreen.vert's; the texel comes from gl_FragCoord
layout(location = 0) out vec4 color;

void main() {
  const vec3 radiance = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * push.exposureScale;
  color = vec4(tonemap(push.mapping, radiance), 1.0);
}
