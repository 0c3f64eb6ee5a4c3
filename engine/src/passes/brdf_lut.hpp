// The split-sum BRDF LUT (frame graph pass "brdf_lut"): an RG16F texture of (A, B) over
// n.v (x) and roughness (y), at texel centres, and the multi-scatter energy term: the
// average directional albedo E_avg(roughness) = 2 integral of (A + B)(mu) mu dmu for
// F0 = 1, one R32F texel per LUT row. A forward shader compensates the energy single
// scattering loses at high roughness with it (Kulla-Conty: f_ms = (1 - E(mu_o))
// (1 - E(mu_i)) / (pi (1 - E_avg))). math/ggx.hpp's integrateSpecularBrdf and
// averageSpecularAlbedo are the CPU references. Default: 128 x 128, 512 samples a texel.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class BrdfLut {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R16G16_SFLOAT;
  static constexpr VkFormat kAverageFormat = VK_FORMAT_R32_SFLOAT;  // (height x 1)
  static constexpr uint32_t kDefaultSize = 128;
  static constexpr uint32_t kDefaultSamples = 512;

  static Result<BrdfLut> create(vk::ContextState& state);

  struct Textures {
    graph::Texture lut;            // mip 0 written, RG16F
    graph::Texture averageAlbedo;  // R32F, lut height x 1
  };
  // Writes both; returns their new versions. The pass object must outlive the graph's
  // execution.
  Textures add(graph::FrameGraph& graph, graph::Texture lut, graph::Texture averageAlbedo,
               uint32_t samples = kDefaultSamples) const;

 private:
  vk::ComputeProgram program_;
};

}  // namespace prism::passes
