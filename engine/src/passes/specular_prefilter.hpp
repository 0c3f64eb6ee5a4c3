// The GGX-prefiltered specular chain (frame graph passes): level 0 is the environment
// itself (copied), level m >= 1 is prefiltered for roughness(m) = m / (M - 1) (see
// math/ggx.hpp) with filtered importance sampling from the environment's mip chain.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class SpecularPrefilter {
 public:
  static constexpr uint32_t kDefaultSamples = 256;

  static Result<SpecularPrefilter> create(Context::State& state);

  // `environment`: RGBA16F cube with a full mip chain; `chain`: RGBA16F cube of the same
  // size (any mip count). `filtered = false` reads mip 0 only (plain importance sampling,
  // for comparisons). Returns the chain's final version. The pass object must outlive
  // the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture environment, graph::Texture chain,
                     uint32_t samples = kDefaultSamples, bool filtered = true) const;

 private:
  Context::State* state_ = nullptr;
  vk::ComputeProgram program_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
