// Reading the environment tiles of environment_tiles.comp: (m, spread), (P, solid angle).
#ifndef PRISM_ENVIRONMENT_TILES_GLSL
#define PRISM_ENVIRONMENT_TILES_GLSL

// The tile's mean of max(0, n.d): exact (n.m) above the horizon; across it, n.d is taken
// as uniform over [c - r, c + r] with the tile's spread r, whose clamped mean is (c + r)^2 / 4r.
float tileClampedCosine(vec3 n, vec4 direction) {
  const float c = dot(n, direction.xyz);
  const float r = max(direction.w, 1e-6);
  const float t = max(c + r, 0.0);
  return c >= r ? c : t * t / (4.0 * r);
}

#endif
