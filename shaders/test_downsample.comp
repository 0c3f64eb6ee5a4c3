#version 460
// Graph test step: mip i = box filter of mip i-1 (exact order: (a + b) + (c + d), x 0.25).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D source;  // a view of mip i-1 only
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D target;

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, imageSize(target)))) return;
  const ivec2 base = texel * 2;
  const vec4 a = texelFetch(source, base, 0);
  const vec4 b = texelFetch(source, base + ivec2(1, 0), 0);
  const vec4 c = texelFetch(source, base + ivec2(0, 1), 0);
  const vec4 d = texelFetch(source, base + ivec2(1, 1), 0);
  imageStore(target, texel, ((a + b) + (c + d)) * 0.25);
}
