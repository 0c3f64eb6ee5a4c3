#version 460
// Graph test producer: mip 0 of a float chain, texel (x, y) = (x, y, x + y, 1) / size.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform writeonly image2D target;

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(target);
  if (any(greaterThanEqual(texel, size))) return;
  imageStore(target, texel, vec4(float(texel.x), float(texel.y), float(texel.x + texel.y), float(size.x)) / float(size.x));
}
