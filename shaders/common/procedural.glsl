// Procedural noise and patterns (math/procedural.cpp is the CPU reference, with the same
// lattice hash): value and gradient noise, fBm, and scene::Pattern's values in [0, 1].
#ifndef PRISM_PROCEDURAL_GLSL
#define PRISM_PROCEDURAL_GLSL

uint latticeHash(ivec3 c) {
  uint h = uint(c.x) * 0x8da6b343u ^ uint(c.y) * 0xd8163841u ^ uint(c.z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

vec3 quinticFade(vec3 t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

float latticeValue(ivec3 c) { return float(latticeHash(c) >> 8) / 16777215.0; }

float gradientDot(ivec3 c, vec3 d) {
  const uint h = latticeHash(c) % 12u;
  const float a = (h & 1u) != 0u ? -1.0 : 1.0, b = (h & 2u) != 0u ? -1.0 : 1.0;
  const uint axis = h >> 2;
  return axis == 0u ? a * d.x + b * d.y : axis == 1u ? a * d.x + b * d.z : a * d.y + b * d.z;
}

float valueNoise(vec3 p) {
  const vec3 cell = floor(p), f = p - cell, w = quinticFade(f);
  const ivec3 i = ivec3(cell);
  const float x00 = mix(latticeValue(i), latticeValue(i + ivec3(1, 0, 0)), w.x);
  const float x10 = mix(latticeValue(i + ivec3(0, 1, 0)), latticeValue(i + ivec3(1, 1, 0)), w.x);
  const float x01 = mix(latticeValue(i + ivec3(0, 0, 1)), latticeValue(i + ivec3(1, 0, 1)), w.x);
  const float x11 = mix(latticeValue(i + ivec3(0, 1, 1)), latticeValue(i + ivec3(1, 1, 1)), w.x);
  return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}

float gradientNoise(vec3 p) {
  const vec3 cell = floor(p), f = p - cell, w = quinticFade(f);
  const ivec3 i = ivec3(cell);
  const float x00 = mix(gradientDot(i, f), gradientDot(i + ivec3(1, 0, 0), f - vec3(1, 0, 0)), w.x);
  const float x10 = mix(gradientDot(i + ivec3(0, 1, 0), f - vec3(0, 1, 0)), gradientDot(i + ivec3(1, 1, 0), f - vec3(1, 1, 0)), w.x);
  const float x01 = mix(gradientDot(i + ivec3(0, 0, 1), f - vec3(0, 0, 1)), gradientDot(i + ivec3(1, 0, 1), f - vec3(1, 0, 1)), w.x);
  const float x11 = mix(gradientDot(i + ivec3(0, 1, 1), f - vec3(0, 1, 1)), gradientDot(i + ivec3(1, 1, 1), f - vec3(1, 1, 1)), w.x);
  return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}

float fbm(vec3 p, uint octaves) {
  float sum = 0.0, amplitude = 1.0, total = 0.0, frequency = 1.0;
  for (uint i = 0u; i < max(octaves, 1u); ++i) {
    sum += amplitude * gradientNoise(p * frequency);
    total += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return sum / total;
}

// 1 checker, 2 value noise, 3 gradient noise, 4 fBm, 5 marble, 6 wood.
float patternValue(uint pattern, vec3 p, uint octaves) {
  if (pattern == 1u) {
    const ivec3 c = ivec3(floor(p));
    return ((c.x + c.y + c.z) & 1) == 0 ? 0.0 : 1.0;
  }
  if (pattern == 2u) return valueNoise(p);
  if (pattern == 3u) return clamp(0.5 + 0.5 * gradientNoise(p), 0.0, 1.0);
  if (pattern == 4u) return clamp(0.5 + 0.5 * fbm(p, octaves), 0.0, 1.0);
  if (pattern == 5u) return 0.5 + 0.5 * sin(6.0 * p.x + 5.0 * fbm(p, octaves));
  if (pattern == 6u) {
    const float rings = 3.0 * length(p.xz) + 0.8 * fbm(p, octaves);
    return rings - floor(rings);
  }
  return 0.0;
}

#endif
