#include "passes/draw_probes.hpp"

#include <cmath>

namespace prism::passes {

bool drawOverlaps(const Draw& draw, const MaterialInfo& info, const glm::vec3& boxMin, const glm::vec3& boxMax) {
  const auto finite = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(draw.boundsMin) || !finite(draw.boundsMax) || info.displacement != Displacement::None) return true;
  // The world box around the transformed object box: its centre moved, its half extent
  // through the absolute linear part.
  const glm::vec3 centre = glm::vec3(draw.world * glm::vec4(0.5f * (draw.boundsMin + draw.boundsMax), 1.0f));
  const glm::vec3 half = 0.5f * (draw.boundsMax - draw.boundsMin);
  const glm::mat3 linear(draw.world);
  glm::vec3 extent(0.0f);
  for (int column = 0; column < 3; ++column) extent += glm::abs(linear[column]) * half[column];
  return glm::all(glm::lessThanEqual(centre - extent, boxMax)) &&
         glm::all(glm::greaterThanEqual(centre + extent, boxMin));
}

std::vector<DrawProbeList> listDrawProbes(const SceneView& scene, const std::vector<uint32_t>& draws,
                                          const LocalProbes& local, bool blended) {
  std::vector<DrawProbeList> lists(draws.size());
  if (!blended) return lists;
  for (size_t d = 0; d < draws.size(); ++d) {
    const Draw& draw = scene.draws[draws[d]];
    const MaterialInfo& info = scene.info(draw.material);
    DrawProbeList& list = lists[d];
    for (uint32_t p = 0; p < local.probes.size() && list.count <= kMaxListedProbes; ++p) {
      const math::ProbeInfluence& influence = local.probes[p].influence;
      if (!drawOverlaps(draw, info, influence.boxMin, influence.boxMax)) continue;
      if (list.count < kMaxListedProbes) list.packed |= p << (8 * list.count);
      ++list.count;
    }
    if (list.count > kMaxListedProbes) list = {kSearchEveryProbe, 0};
  }
  return lists;
}

}  // namespace prism::passes
