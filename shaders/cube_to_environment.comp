#version 460
// Cube -> equirect or sphere-map image. The cube mip is chosen from the angle between
// neighbouring output pixels against the cube's texel angle. Sphere-map pixels outside
// the ball are transparent black.
#extension GL_GOOGLE_include_directive : require
#include "environment_mapping.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform samplerCube cube;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D target;
layout(push_constant) uniform Push {
  uint mapping;  // kLayoutEquirect or kLayoutSphereMap
} push;

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(target);
  if (any(greaterThanEqual(texel, size))) return;
  const vec2 uv = (vec2(texel) + 0.5) / vec2(size);
  if (push.mapping == kLayoutSphereMap && length(2.0 * uv - 1.0) > 1.0) {
    imageStore(target, texel, vec4(0.0));
    return;
  }
  const vec3 d = environmentDirection(push.mapping, uv);
  const vec3 dx = environmentDirection(push.mapping, uv + vec2(1.0 / float(size.x), 0.0));
  const vec3 dy = environmentDirection(push.mapping, uv + vec2(0.0, 1.0 / float(size.y)));
  const float angle = max(acos(clamp(dot(d, dx), -1.0, 1.0)), acos(clamp(dot(d, dy), -1.0, 1.0)));
  const float cubeTexelAngle = 2.0 / float(textureSize(cube, 0).x);
  const float lod = max(0.0, log2(max(angle / cubeTexelAngle, 1e-6)));
  imageStore(target, texel, vec4(textureLod(cube, d, lod).rgb, 1.0));
}
