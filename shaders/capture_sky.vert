#version 460
// The capture's background: a full-face triangle at the far plane.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "capture_push.glsl"
#include "fullscreen.glsl"

layout(location = 0) out vec2 ndc;
layout(location = 1) flat out uint face;

void main() {
  ndc = fullscreenUv(gl_VertexIndex) * 2.0 - 1.0;
  face = push.faceBase + gl_ViewIndex;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
