// The GGX-prefiltered specular chain (frame graph passes): level 0 is the environment
// itself (copied), level m >= 1 is prefiltered for roughness(m) = m / (M - 1) (see
// math/ggx.hpp). Smooth levels use filtered importance sampling from the environment's
// mip chain; levels at or above SpecularSettings::tileRoughness sum the lobe over the
// environment tiles instead (environment_tiles.hpp), where few samples would alias on
// small bright lights and the mips FIS would need are too coarse to be faithful.
#pragma once

#include <vector>

#include "passes/environment_tiles.hpp"
#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

struct SpecularSettings {
  static constexpr uint32_t kDefaultSamples = 256;
  uint32_t samples = kDefaultSamples;  // GGX samples per texel, every level
  // When not empty, level m >= 1 takes samplesPerLevel[m - 1] instead (the last entry
  // repeats for the levels past the end).
  std::vector<uint32_t> samplesPerLevel;
  bool filtered = true;  // false: plain importance sampling from mip 0 at every level, for comparisons
  float tileRoughness = 0.3f;  // levels this rough or rougher use the tile quadrature; > 1: never

  uint32_t samplesFor(uint32_t mip) const;
};

class SpecularPrefilter {
 public:

  static Result<SpecularPrefilter> create(Context::State& state);

  // `environment`: RGBA16F cube with a full mip chain; `chain`: RGBA16F cube of the same
  // size (any mip count). Returns the chain's final version. The pass object must
  // outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture environment, graph::Texture chain,
                     const SpecularSettings& settings = {}) const;

 private:
  Context::State* state_ = nullptr;
  vk::ComputeProgram program_;
  vk::ComputeProgram tileProgram_;
  EnvironmentTiles tiles_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
