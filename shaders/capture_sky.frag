#version 460
// Sky colour, or (skyMode 1) the view direction itself, so tests can check that the
// captured cube returns direction d when sampled at d.
#extension GL_GOOGLE_include_directive : require
#include "capture_push.glsl"
#include "capture_views.glsl"

layout(location = 0) in vec2 ndc;
layout(location = 1) flat in uint face;
layout(location = 0) out vec4 color;

void main() {
  if (push.skyMode == 1u) {
    const vec3 d = kFaceForward[face] + ndc.x * kFaceRight[face] + ndc.y * kFaceDown[face];
    color = vec4(normalize(d), 1.0);
  } else {
    color = push.skyColor;
  }
}
