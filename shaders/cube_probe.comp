#version 460
// Samples a cube at given directions: out[i] = texture(cube, directions[i]). Tests use
// it to check what texture(samplerCube, d) really returns.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform samplerCube cube;
layout(set = 0, binding = 1, std430) readonly buffer Directions {
  vec4 directions[];
};
layout(set = 0, binding = 2, std430) writeonly buffer Samples {
  vec4 samples[];
};
layout(push_constant) uniform Push {
  uint count;
} push;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= push.count) return;
  samples[i] = textureLod(cube, directions[i].xyz, 0.0);
}
