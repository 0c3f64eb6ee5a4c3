#version 460
// One triangle from push constants (clip-space xy per corner), with a colour per corner.
layout(push_constant) uniform Push {
  vec4 corners[3];  // xy: clip position; zw unused
} push;

layout(location = 0) out vec3 color;

const vec3 kColors[3] = vec3[](vec3(1.0, 0.1, 0.1), vec3(0.1, 1.0, 0.1), vec3(0.1, 0.1, 1.0));

void main() {
  gl_Position = vec4(push.corners[gl_VertexIndex].xy, 0.0, 1.0);
  color = kColors[gl_VertexIndex];
}
