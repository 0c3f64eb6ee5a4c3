// Push constants of the cube-capture pipelines (passes/cubemap_capture.cpp).
#ifndef PRISM_CAPTURE_PUSH_GLSL
#define PRISM_CAPTURE_PUSH_GLSL

layout(push_constant) uniform CapturePush {
  mat4 model;
  vec4 probeNear;   // xyz probe, w near
  vec4 skyColor;    // the sky in CaptureSky::Color mode
  float far;
  uint faceBase;    // per-face passes: the face; multiview: 0 (+ gl_ViewIndex)
  uint material;
  uint skyMode;     // 0 colour, 1 view direction (orientation tests)
} push;

#endif
