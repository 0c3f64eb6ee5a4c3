// Irradiance cube (frame graph passes) by direct cosine convolution of the source cube:
// E(n) = integral of L(d) max(0, n.d) dOmega, stored per texel (default 32 x 32 per
// face); a white furnace (L = 1) gives pi.
//
// "irradiance_cube.convolve" sums the roots of the source's tile tree
// (environment_tiles.hpp) per output texel: exact (n.M per channel) for roots above the
// horizon; roots across it are clipped to it (exact for one radiance), or opened when
// larger than kHorizonRadius or bright (a sun).
#pragma once

#include "passes/environment_tiles.hpp"
#include "passes/radiance_store.hpp"
#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class IrradianceCube {
 public:
  static constexpr uint32_t kDefaultSize = 32;
  // Radians. The roots (4x4 a face, radius ~0.35) stay whole across the horizon unless
  // bright: the test environments are within 0.2% of the brute force so.
  static constexpr float kHorizonRadius = 0.4f;

  static Result<IrradianceCube> create(vk::ContextState& state);

  // Writes mip 0 of the cube at layers [baseLayer, baseLayer + 6) of `irradiance` (a cube
  // array: a runtime probe set) through `store` (scaled, clamped, counted); returns its
  // new version. The pass object must outlive
  // the graph's execution.
  // `tiles`: the source's tile tree (EnvironmentTiles::add; one tree can serve several
  // passes).
  graph::Texture add(graph::FrameGraph& graph, graph::Texture source, const EnvironmentTiles::Tiles& tiles,
                     graph::Texture irradiance, RadianceStore& store, uint32_t baseLayer = 0) const;

 private:
  vk::ComputeProgram convolve_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
