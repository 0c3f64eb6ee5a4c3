// The split-sum BRDF LUT (frame graph pass): an RG16F texture of (A, B) over n.v (x)
// and roughness (y), at texel centres; math/ggx.hpp's integrateSpecularBrdf is its CPU
// reference. The default is 128 x 128 at 512 samples a texel.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class BrdfLut {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R16G16_SFLOAT;
  static constexpr uint32_t kDefaultSize = 128;
  static constexpr uint32_t kDefaultSamples = 512;

  static Result<BrdfLut> create(Context::State& state);

  // Writes mip 0 of `lut` (RG16F); returns its new version. The pass object must
  // outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture lut, uint32_t samples = kDefaultSamples) const;

 private:
  vk::ComputeProgram program_;
};

}  // namespace prism::passes
