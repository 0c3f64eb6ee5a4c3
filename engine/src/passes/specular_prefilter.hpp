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
#include "passes/radiance_store.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/passes/specular_settings.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class SpecularPrefilter {
 public:
  // Radians: larger tiles straddle the horizon too coarsely for the rough levels' wide
  // cosine (1% and more at roughness 1). 0.1 is an 8x8-texel tile of a 128 face.
  static constexpr float kMaxTileRadius = 0.1f;
  static Result<SpecularPrefilter> create(vk::ContextState& state);

  // `environment`: RGBA32F cube with a full mip chain; `chain`: a cube of the same size
  // (any mip count) of `store`'s storage, which every level is written through (scaled,
  // clamped, counted). Returns the chain's final version. The pass object must outlive
  // the graph's execution.
  // `tiles`: the environment's tile tree (EnvironmentTiles::add; one tree can serve
  // several passes), read by the rough levels.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture environment,
                     const EnvironmentTiles::Tiles& tiles, graph::Texture chain, RadianceStore& store,
                     const SpecularSettings& settings = {}) const;
  // One level of it (what add() does per level), into the cube at layers [baseLayer,
  // baseLayer + 6) of `chain` (a cube array: a runtime probe set). `tiles` may be null
  // when readsTiles says the level does not read them.
  graph::Texture addLevel(graph::FrameGraph& graph, graph::Texture environment,
                          const EnvironmentTiles::Tiles* tiles, graph::Texture chain, RadianceStore& store,
                          uint32_t mip, const SpecularSettings& settings, uint32_t baseLayer = 0) const;
  static bool readsTiles(uint32_t mip, uint32_t levels, const SpecularSettings& settings);

 private:
  vk::ContextState* state_ = nullptr;
  vk::ComputeProgram program_;
  vk::ComputeProgram tileProgram_;
  vk::ComputeProgram lobeProgram_;
  vk::ComputeProgram storeProgram_;  // level 0 into another format or scale
  vk::Sampler sampler_;
};

}  // namespace prism::passes
