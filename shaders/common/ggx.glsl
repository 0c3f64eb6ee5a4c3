// GGX pieces; the same code as engine/src/math/ggx.cpp. alpha = roughness^2.
#ifndef PRISM_GGX_GLSL
#define PRISM_GGX_GLSL

const float kGgxPi = 3.14159265358979323846;

vec2 hammersley(uint i, uint n) {
  return vec2(float(i) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

float ggxDistribution(float noh, float alpha) {
  const float a2 = alpha * alpha;
  const float d = noh * noh * (a2 - 1.0) + 1.0;
  return a2 / (kGgxPi * d * d);
}

vec3 importanceSampleGgx(vec2 xi, float alpha, vec3 normal) {
  const float phi = 2.0 * kGgxPi * xi.x;
  const float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
  const float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
  const vec3 h = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
  const vec3 up = abs(normal.z) < 0.999 ? vec3(0, 0, 1) : vec3(1, 0, 0);
  const vec3 tangent = normalize(cross(up, normal));
  const vec3 bitangent = cross(normal, tangent);
  return normalize(tangent * h.x + bitangent * h.y + normal * h.z);
}

float smithGgxCorrelatedVisibility(float nov, float nol, float alpha) {
  const float a2 = alpha * alpha;
  const float v = nol * sqrt(nov * nov * (1.0 - a2) + a2);
  const float l = nov * sqrt(nol * nol * (1.0 - a2) + a2);
  return 0.5 / (v + l);
}

#endif
