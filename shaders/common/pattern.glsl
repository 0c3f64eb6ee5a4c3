// The known test pattern of the foundation's storage-image test; the CPU side in
// tests/gpu/compute_pattern_test.cpp computes the same words.
#ifndef PRISM_PATTERN_GLSL
#define PRISM_PATTERN_GLSL

uvec4 prismPattern(uvec2 texel, uint seed) {
  return uvec4(texel.x, texel.y, texel.x ^ texel.y ^ seed, texel.x * 65599u + texel.y * 31u + seed);
}

#endif
