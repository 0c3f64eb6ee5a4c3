// Which local probes each draw of the forward pass blends: those whose influence boxes
// overlap the draw's world bounds (a probe outside them weighs 0 at every fragment of the
// draw), so a fragment pays for the probes around its draw, not for every probe of the
// frame. The forward pipelines take the count as a specialization constant
// (shaders/common/forward_shading.glsl kDrawProbes) and the indices as a push constant.
#pragma once

#include <cstdint>
#include <vector>

#include "prism/passes/probe_lighting.hpp"
#include "prism/passes/scene_view.hpp"

namespace prism::passes {

// A draw lists up to kMaxListedProbes (as many as a point blends, so with them all listed
// the blend order decides nothing); a draw that more overlap searches every probe of the
// frame instead (kSearchEveryProbe).
inline constexpr uint32_t kMaxListedProbes = 4, kSearchEveryProbe = kMaxListedProbes + 1;
static_assert(LocalProbes::kMaxProbes <= 256, "listed probe indices are 8 bits");

struct DrawProbeList {
  uint32_t count = 0;   // 0..kMaxListedProbes, or kSearchEveryProbe
  uint32_t packed = 0;  // listed probe i's index (into LocalProbes::probes) in bits 8i..8i+7

  uint32_t probe(uint32_t i) const { return (packed >> (8 * i)) & 0xFF; }
};

// Whether the world bounds of `draw` overlap the box [boxMin, boxMax]; always for an
// unbounded draw and a displaced material (it moves past its vertices' bounds).
bool drawOverlaps(const Draw& draw, const MaterialInfo& info, const glm::vec3& boxMin, const glm::vec3& boxMax);

// The list of each of `draws` (indices into scene.draws); all empty when `blended` is false.
std::vector<DrawProbeList> listDrawProbes(const SceneView& scene, const std::vector<uint32_t>& draws,
                                          const LocalProbes& local, bool blended);

}  // namespace prism::passes
