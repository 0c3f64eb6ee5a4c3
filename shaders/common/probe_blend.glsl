// Local reflection probes blended over the global probe (passes/probe_lighting.hpp's
// LocalProbes), the GLSL of math/probe_blend.hpp, which documents the rule and holds the
// CPU reference the tests compare with:
//   weight = clamp(distance to the nearest influence-box face / blend distance, 0, 1)
//   (1 everywhere inside for a blend distance of 0, 0 outside); up to kMaxBlendedProbes
//   probes, higher priority first, then the larger weight, then the lower index; weights
//   summing above 1 are normalised, otherwise the global probe takes 1 - their sum.
// Needs `localProbes[]` and frame.options.w (their count) declared before it; for the
// per-draw lists (passes/draw_probes.hpp) also kDrawProbes, kSearchEveryProbe and
// push.localProbes.
#ifndef PRISM_PROBE_BLEND_GLSL
#define PRISM_PROBE_BLEND_GLSL

const uint kMaxBlendedProbes = 4u;

struct ProbeBlend {
  uint count;
  uint probe[kMaxBlendedProbes];
  float weight[kMaxBlendedProbes];
  float environment;  // the global probe's share
};

float probeInfluenceWeight(LocalProbe p, vec3 point) {
  const vec3 inside = min(point - p.influenceMin.xyz, p.influenceMax.xyz - point);
  const float depth = min(min(inside.x, inside.y), inside.z);
  if (depth < 0.0) return 0.0;
  if (p.influenceMin.w <= 0.0) return 1.0;
  return min(depth / p.influenceMin.w, 1.0);
}

// Whether probe a (weight wa) goes before probe b (weight wb).
bool blendsBefore(uint a, float wa, uint b, float wb) {
  const float pa = localProbes[a].influenceMax.w, pb = localProbes[b].influenceMax.w;
  if (pa != pb) return pa > pb;
  if (wa != wb) return wa > wb;
  return a < b;
}

ProbeBlend blendProbes(vec3 point) {
  ProbeBlend blend;
  blend.count = 0u;
  for (uint i = 0u; i < frame.options.w; ++i) {
    const float w = probeInfluenceWeight(localProbes[i], point);
    if (w <= 0.0) continue;
    uint slot = blend.count;
    while (slot > 0u && blendsBefore(i, w, blend.probe[slot - 1u], blend.weight[slot - 1u])) --slot;
    if (slot >= kMaxBlendedProbes) continue;
    for (uint j = min(blend.count, kMaxBlendedProbes - 1u); j > slot; --j) {
      blend.probe[j] = blend.probe[j - 1u];
      blend.weight[j] = blend.weight[j - 1u];
    }
    blend.probe[slot] = i;
    blend.weight[slot] = w;
    blend.count = min(blend.count + 1u, kMaxBlendedProbes);
  }
  float sum = 0.0;
  for (uint i = 0u; i < blend.count; ++i) sum += blend.weight[i];
  blend.environment = sum > 1.0 ? 0.0 : 1.0 - sum;
  if (sum > 1.0) {
    for (uint i = 0u; i < blend.count; ++i) blend.weight[i] /= sum;
  }
  return blend;
}

// The blend of the draw's listed probes at `point`: with no more than kMaxBlendedProbes of
// them, every one with a weight takes part, so the order above decides nothing.
ProbeBlend listedBlend(vec3 point) {
  ProbeBlend blend;
  blend.count = kDrawProbes;
  float sum = 0.0;
  for (uint k = 0u; k < kDrawProbes; ++k) {
    blend.probe[k] = (push.localProbes >> (8u * k)) & 0xFFu;
    blend.weight[k] = probeInfluenceWeight(localProbes[blend.probe[k]], point);
    sum += blend.weight[k];
  }
  blend.environment = sum > 1.0 ? 0.0 : 1.0 - sum;
  if (sum > 1.0) {
    for (uint k = 0u; k < kDrawProbes; ++k) blend.weight[k] /= sum;
  }
  return blend;
}

// The draw's blend at `point`: its list, or the search over every probe of the frame.
ProbeBlend drawBlend(vec3 point) { return kDrawProbes == kSearchEveryProbe ? blendProbes(point) : listedBlend(point); }

#endif
