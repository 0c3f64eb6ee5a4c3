#version 460
// Writes prismPattern() to every texel of a storage image.
#extension GL_GOOGLE_include_directive : require
#include "pattern.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32ui) uniform writeonly uimage2D target;
layout(push_constant) uniform Push {
  uint seed;
} push;

void main() {
  const uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, uvec2(imageSize(target))))) return;
  imageStore(target, ivec2(texel), prismPattern(texel, push.seed));
}
