// Equirect and sphere-map layouts; the same code as engine/src/math/environment_mapping.cpp
// (see there for the conventions). (u, v) in [0, 1], v down the image.
#ifndef PRISM_ENVIRONMENT_MAPPING_GLSL
#define PRISM_ENVIRONMENT_MAPPING_GLSL

const float kPi = 3.14159265358979323846;
const uint kLayoutEquirect = 0u;
const uint kLayoutSphereMap = 1u;

vec2 equirectFromDirection(vec3 d) {
  d = normalize(d);
  return vec2(atan(d.x, -d.z) / (2.0 * kPi) + 0.5, acos(clamp(d.y, -1.0, 1.0)) / kPi);
}

vec3 directionFromEquirect(vec2 uv) {
  const float phi = (uv.x - 0.5) * 2.0 * kPi;
  const float theta = uv.y * kPi;
  return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

vec2 sphereMapFromDirection(vec3 r) {
  r = normalize(r);
  const float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  if (m < 1e-12) return vec2(0.5, 0.0);
  return vec2(0.5 + r.x / m, 0.5 - r.y / m);
}

vec3 directionFromSphereMap(vec2 uv) {
  vec2 p = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
  const float r2 = dot(p, p);
  if (r2 > 1.0) p /= sqrt(r2);
  const float nz = sqrt(max(0.0, 1.0 - dot(p, p)));
  return normalize(vec3(2.0 * nz * p.x, 2.0 * nz * p.y, 2.0 * nz * nz - 1.0));
}

vec2 environmentUv(uint mapping, vec3 d) {
  return mapping == kLayoutEquirect ? equirectFromDirection(d) : sphereMapFromDirection(d);
}

vec3 environmentDirection(uint mapping, vec2 uv) {
  return mapping == kLayoutEquirect ? directionFromEquirect(uv) : directionFromSphereMap(uv);
}

#endif
