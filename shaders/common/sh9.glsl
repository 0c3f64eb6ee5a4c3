// Real SH basis up to band 2 (order as engine/src/math/sh9.hpp) and cube texel solid
// angles (as engine/src/math/cube_map.cpp).
#ifndef PRISM_SH9_GLSL
#define PRISM_SH9_GLSL

void shBasis(vec3 d, out float basis[9]) {
  basis[0] = 0.282095;
  basis[1] = 0.488603 * d.y;
  basis[2] = 0.488603 * d.z;
  basis[3] = 0.488603 * d.x;
  basis[4] = 1.092548 * d.x * d.y;
  basis[5] = 1.092548 * d.y * d.z;
  basis[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
  basis[7] = 1.092548 * d.x * d.z;
  basis[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}

float cornerArea(float x, float y) { return atan(x * y, sqrt(x * x + y * y + 1.0)); }

float cubeTexelSolidAngle(uvec2 texel, uint size) {
  const float step = 2.0 / float(size);
  const float x0 = -1.0 + float(texel.x) * step, x1 = x0 + step;
  const float y0 = -1.0 + float(texel.y) * step, y1 = y0 + step;
  return cornerArea(x0, y0) - cornerArea(x0, y1) - cornerArea(x1, y0) + cornerArea(x1, y1);
}

#endif
