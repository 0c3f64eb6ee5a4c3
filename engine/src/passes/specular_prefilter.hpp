// The GGX-prefiltered specular chain (frame graph passes): level 0 is the environment
// itself (copied), level m >= 1 is prefiltered for roughness(m) = m / (M - 1) (see
// math/ggx.hpp). Smooth levels use filtered importance sampling from the environment's
// mip chain; levels at or above SpecularSettings::tileRoughness sum the lobe over the
// environment tiles instead (environment_tiles.hpp), where few samples would alias on
// small bright lights and the mips FIS would need are too coarse to be faithful.
#pragma once

#include <string>
#include <vector>

#include "passes/environment_tiles.hpp"
#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

struct SpecularSettings {
  static constexpr uint32_t kDefaultSamples = 256;
  // GGX samples per texel at level 1; each sampled level after it doubles them, up to 4x:
  // FIS error grows with roughness at a fixed count, and each level has 4x fewer texels.
  uint32_t samples = kDefaultSamples;
  // When not empty, level m >= 1 takes samplesPerLevel[m - 1] instead (the last entry
  // repeats for the levels past the end).
  std::vector<uint32_t> samplesPerLevel;
  bool filtered = true;  // false: plain importance sampling from mip 0 at every level, for comparisons
  // FIS reads mip 0.5 log2(sample solid angle / texel solid angle) + lodBias. The usual
  // +1 over-blurs narrow lobes: at 0.5 the smooth levels are 20-50% closer to the brute
  // force (BENCHMARKS.md).
  float lodBias = 0.5f;
  float tileRoughness = 0.3f;  // levels this rough or rougher use the tile quadrature; > 1: never
  // The tile quadrature sums the coarsest tiles no wider than tileRadius * alpha (and at
  // most kMaxTileRadius): a quarter of the taps per step up. Smaller is more exact and
  // slower; 0.7 keeps the tests' tile levels within 0.1-0.8% of the brute force.
  float tileRadius = 0.7f;

  static constexpr uint32_t kMaxSamples = 65536;  // the most samples a setting may ask for

  uint32_t samplesFor(uint32_t mip) const;
  // Why these settings cannot be used (a count of 0 or above kMaxSamples, a lod bias that
  // is not finite, a tile radius <= 0...); empty when they can. add() fails the graph
  // compile with it.
  std::string problem() const;
};

class SpecularPrefilter {
 public:
  // Radians: larger tiles straddle the horizon too coarsely for the rough levels' wide
  // cosine (1% and more at roughness 1). 0.1 is an 8x8-texel tile of a 128 face.
  static constexpr float kMaxTileRadius = 0.1f;
  static Result<SpecularPrefilter> create(vk::ContextState& state);

  // `environment`: RGBA16F cube with a full mip chain; `chain`: RGBA16F cube of the same
  // size (any mip count). Returns the chain's final version. The pass object must
  // outlive the graph's execution.
  // `tiles`: the environment's tile tree (EnvironmentTiles::add; one tree can serve
  // several passes), read by the rough levels.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture environment,
                     const EnvironmentTiles::Tiles& tiles, graph::Texture chain,
                     const SpecularSettings& settings = {}) const;

 private:
  vk::ContextState* state_ = nullptr;
  vk::ComputeProgram program_;
  vk::ComputeProgram tileProgram_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
