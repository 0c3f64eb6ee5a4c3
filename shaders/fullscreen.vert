#version 460
#extension GL_GOOGLE_include_directive : require
#include "fullscreen.glsl"

layout(location = 0) out vec2 uv;

void main() {
  uv = fullscreenUv(gl_VertexIndex);
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
