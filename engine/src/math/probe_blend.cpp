#include "prism/math/probe_blend.hpp"

#include <glm/common.hpp>

#include <algorithm>

namespace prism::math {

float probeInfluenceWeight(const ProbeInfluence& probe, const glm::vec3& point) {
  const glm::vec3 inside = glm::min(point - probe.boxMin, probe.boxMax - point);
  const float depth = std::min({inside.x, inside.y, inside.z});
  if (depth < 0.0f) return 0.0f;
  if (probe.blendDistance <= 0.0f) return 1.0f;
  return std::min(depth / probe.blendDistance, 1.0f);
}

ProbeBlend blendProbes(std::span<const ProbeInfluence> probes, const glm::vec3& point) {
  ProbeBlend blend;
  // Keep the best kMaxBlendedProbes candidates in order: priority, weight, index.
  const auto better = [&](uint32_t a, float wa, uint32_t b, float wb) {
    if (probes[a].priority != probes[b].priority) return probes[a].priority > probes[b].priority;
    if (wa != wb) return wa > wb;
    return a < b;
  };
  for (uint32_t i = 0; i < probes.size(); ++i) {
    const float w = probeInfluenceWeight(probes[i], point);
    if (w <= 0.0f) continue;
    uint32_t slot = blend.count;
    while (slot > 0 && better(i, w, blend.probe[slot - 1], blend.weight[slot - 1])) --slot;
    if (slot >= kMaxBlendedProbes) continue;
    const uint32_t last = std::min(blend.count, kMaxBlendedProbes - 1);
    for (uint32_t j = last; j > slot; --j) {
      blend.probe[j] = blend.probe[j - 1];
      blend.weight[j] = blend.weight[j - 1];
    }
    blend.probe[slot] = i;
    blend.weight[slot] = w;
    blend.count = std::min(blend.count + 1, kMaxBlendedProbes);
  }
  float sum = 0.0f;
  for (uint32_t i = 0; i < blend.count; ++i) sum += blend.weight[i];
  if (sum > 1.0f) {
    for (uint32_t i = 0; i < blend.count; ++i) blend.weight[i] /= sum;
    blend.environment = 0.0f;
  } else {
    blend.environment = 1.0f - sum;
  }
  return blend;
}

}  // namespace prism::math
