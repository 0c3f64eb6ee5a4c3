#version 460
// The capture's background for layered capture: instance i covers face (layer) i.
#extension GL_GOOGLE_include_directive : require
#extension GL_ARB_shader_viewport_layer_array : require
#include "capture_push.glsl"
#include "fullscreen.glsl"

layout(location = 0) out vec2 ndc;
layout(location = 1) flat out uint face;

void main() {
  ndc = fullscreenUv(gl_VertexIndex) * 2.0 - 1.0;
  face = push.faceBase + uint(gl_InstanceIndex);
  gl_Position = vec4(ndc, 1.0, 1.0);
  gl_Layer = int(face);
}
