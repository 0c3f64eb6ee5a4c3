// Irradiance cube (frame graph passes) by direct cosine convolution of the source cube:
// E(n) = integral of L(d) max(0, n.d) dOmega, stored per texel (RGBA16F, default 32 x
// 32 per face); a white furnace (L = 1) gives pi.
//
// "irradiance_cube.tiles" sums the source into environment tiles (environment_tiles.hpp),
// "irradiance_cube.convolve" sums those per output texel: exact for tiles of one colour
// above the horizon, a spread-softened clamp for tiles across it.
#pragma once

#include "passes/environment_tiles.hpp"
#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class IrradianceCube {
 public:
  static constexpr uint32_t kDefaultSize = 32;
  // Tiles per face side. 16 (5.6 degree tiles) would be 4x cheaper but misses 1% next
  // to a small bright sun (the tests' 64 sun); 32 keeps it at 0.76%.
  static constexpr uint32_t kTileGrid = 32;

  static Result<IrradianceCube> create(Context::State& state);

  // Writes mip 0 of `irradiance`; returns its new version. The pass object must outlive
  // the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture source, graph::Texture irradiance) const;

 private:
  EnvironmentTiles tiles_;
  vk::ComputeProgram convolve_;
};

}  // namespace prism::passes
