#version 460
// SH9 projection, step 2: one workgroup sums every block's partial into the 9 final
// coefficients (vec4 each, w unused).
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Partials {
  vec4 partials[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Coefficients {
  vec4 coefficients[9];
};
layout(push_constant) uniform Push {
  uint blocks;
} push;

shared vec3 sums[64][9];

void main() {
  const uint local = gl_LocalInvocationIndex;
  for (int i = 0; i < 9; ++i) sums[local][i] = vec3(0.0);
  for (uint block = local; block < push.blocks; block += 64u) {
    for (int i = 0; i < 9; ++i) sums[local][i] += partials[block * 9u + uint(i)].rgb;
  }
  barrier();
  for (uint stride = 32u; stride > 0u; stride >>= 1u) {
    if (local < stride) {
      for (int i = 0; i < 9; ++i) sums[local][i] += sums[local + stride][i];
    }
    barrier();
  }
  if (local == 0u) {
    for (int i = 0; i < 9; ++i) coefficients[i] = vec4(sums[0][i], 0.0);
  }
}
