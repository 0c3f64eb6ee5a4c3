#version 460
// A fullscreen triangle on the far plane (depth 1): drawn with depth test LESS_OR_EQUAL
// after the scene, it fills only what no geometry covered.
#extension GL_GOOGLE_include_directive : require
#include "fullscreen.glsl"

layout(location = 0) out vec2 ndc;

void main() {
  ndc = fullscreenUv(gl_VertexIndex) * 2.0 - 1.0;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
