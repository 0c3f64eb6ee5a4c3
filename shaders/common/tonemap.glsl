// Display mappings of scene-referred radiance; the CPU references are in
// engine/src/math/tonemap.cpp. Inputs are already scaled by the exposure.
#ifndef PRISM_TONEMAP_GLSL
#define PRISM_TONEMAP_GLSL

const uint kTonemapNone = 0, kTonemapAces = 1, kTonemapReinhard = 2, kTonemapNeutral = 3;

// Stephen Hill's fit of the ACES RRT + sRGB ODT (BT.709 primaries in and out).
vec3 tonemapAces(vec3 c) {
  const mat3 toRrt = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
  const mat3 fromOdt = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
  const vec3 v = toRrt * c;
  const vec3 fitted = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
  return clamp(fromOdt * fitted, 0.0, 1.0);
}

vec3 tonemapReinhard(vec3 c) { return c / (1.0 + c); }

// Khronos PBR Neutral: colours with a peak below 0.76 only lose a small toe offset (0.04
// at most), brighter ones compress towards white keeping their hue.
vec3 tonemapNeutral(vec3 c) {
  const float start = 0.8 - 0.04, desaturation = 0.15;
  const float x = min(c.r, min(c.g, c.b));
  const float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  c -= offset;
  const float peak = max(c.r, max(c.g, c.b));
  if (peak < start) return c;
  const float d = 1.0 - start;
  const float newPeak = 1.0 - d * d / (peak + d - start);
  c *= newPeak / peak;
  const float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(c, vec3(newPeak), g);
}

vec3 tonemap(uint mapping, vec3 c) {
  c = max(c, vec3(0.0));
  if (mapping == kTonemapAces) return tonemapAces(c);
  if (mapping == kTonemapReinhard) return tonemapReinhard(c);
  if (mapping == kTonemapNeutral) return tonemapNeutral(c);
  return c;
}

#endif
