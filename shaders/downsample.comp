#version 460
// Mip i from mip i-1 of a 2D, array or cube texture (z = layer): one bilinear tap at the
// centre of each 2x2 block, which is the exact box filter for even sizes.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray source;  // a view of mip i-1, all layers
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray target;  // mip i

void main() {
  const ivec3 id = ivec3(gl_GlobalInvocationID);
  const ivec2 size = imageSize(target).xy;
  if (any(greaterThanEqual(id.xy, size))) return;
  const vec2 uv = (vec2(id.xy) + 0.5) / vec2(size);
  imageStore(target, id, textureLod(source, vec3(uv, float(id.z)), 0.0));
}
