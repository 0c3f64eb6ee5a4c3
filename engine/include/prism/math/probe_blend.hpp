// Which local reflection probes light a point, and how much each (the forward pass's
// blending, shaders/common/probe_blend.glsl, written here for the CPU and its tests).
//
// A probe lights the points inside its influence box. Its weight there is the point's
// distance to the nearest face of the box over the probe's blend distance, clamped to
// [0, 1]: 0 on the boundary, 1 deeper than the blend distance (a blend distance of 0:
// 1 everywhere inside). Up to kMaxBlendedProbes probes blend, higher priority first (then
// the larger weight, then the lower index). If their weights sum above 1 they are
// normalised to 1; otherwise the global environment takes the rest, 1 minus the sum.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <span>

namespace prism::math {

inline constexpr uint32_t kMaxBlendedProbes = 4;

struct ProbeInfluence {
  glm::vec3 boxMin{-1.0f}, boxMax{1.0f};  // world space, axis aligned
  float blendDistance = 0.5f;             // metres, >= 0
  float priority = 0.0f;                  // higher wins a slot
};

struct ProbeBlend {
  uint32_t count = 0;                               // probes used, at most kMaxBlendedProbes
  std::array<uint32_t, kMaxBlendedProbes> probe{};  // indices into the span given
  std::array<float, kMaxBlendedProbes> weight{};    // after normalisation
  float environment = 1.0f;                         // the global environment's share
};

// The weight of one probe at `point` before normalisation (0 outside its box).
float probeInfluenceWeight(const ProbeInfluence& probe, const glm::vec3& point);

ProbeBlend blendProbes(std::span<const ProbeInfluence> probes, const glm::vec3& point);

}  // namespace prism::math
