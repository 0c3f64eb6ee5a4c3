// How the GGX specular chain is prefiltered (ibl::ProbePasses; the defaults are what the
// bake tool and the renderer use). Level m >= 1 of the chain is prefiltered for
// roughness m / (levels - 1), every level by a quadrature over the environment's tiles:
// smooth ones adaptive, down to the texels, rough ones over one level of tiles. Filtered
// importance sampling (FIS) from the environment's mip chain remains as an option.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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
  // Levels smoother than tileRoughness: an adaptive quadrature over the tile tree, exact
  // under the lobe's peak (shaders/specular_lobe.comp). From the roots, a tile is opened
  // into its children where its radius (radians) exceeds lobeOpening x its distance from
  // the texels' directions + peakOpening x roughness, down to the texels (Barnes-Hut).
  // Smaller is more exact and slower (BENCHMARKS.md); lobeOpening 0: filtered importance
  // sampling instead, with `samples`.
  float lobeOpening = 0.25f;
  float peakOpening = 0.125f;
  static constexpr float kMaxOpening = 4.0f;

  static constexpr uint32_t kMaxSamples = 65536;  // the most samples a setting may ask for

  uint32_t samplesFor(uint32_t mip) const;
  // Why these settings cannot be used (a count of 0 or above kMaxSamples, a lod bias that
  // is not finite, a tile radius <= 0...); empty when they can. add() fails the graph
  // compile with it.
  std::string problem() const;
};

}  // namespace prism::passes
