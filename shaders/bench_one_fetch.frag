#version 460
// The forward bench's fixed reference pass (tests/bench/one_fetch_reference.cpp): one
// textureLod of the environment a pixel along the pixel's view ray (as a skybox looks it
// up), into the forward pass's colour format. Keep it as it is: every forward ratio in
// BENCHMARKS.md is measured against it.
layout(push_constant) uniform OneFetchPush {
  mat4 inverseViewProjection;
} push;
layout(set = 0, binding = 0) uniform samplerCube environment;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
  const vec4 far = push.inverseViewProjection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
  const vec4 near = push.inverseViewProjection * vec4(uv * 2.0 - 1.0, 0.0, 1.0);
  color = vec4(textureLod(environment, far.xyz / far.w - near.xyz / near.w, 0.0).rgb, 1.0);
}
