// Irradiance cube (frame graph passes) by direct cosine convolution of the source cube:
// E(n) = integral of L(d) max(0, n.d) dOmega, stored per texel (RGBA16F, default 32 x
// 32 per face); a white furnace (L = 1) gives pi.
//
// Two passes: "irradiance_cube.gather" sums tiles of the first source mip no larger than
// kMaxSourceSize (the source needs its mip chain) into at most kGrid x kGrid lights per
// face, each with its exact power and luminance-weighted mean direction;
// "irradiance_cube.convolve" sums those lights per output texel. Exact for tiles of one
// colour above the horizon, so the cost no longer grows with the source's resolution.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class IrradianceCube {
 public:
  static constexpr uint32_t kDefaultSize = 32;
  static constexpr uint32_t kMaxSourceSize = 128;
  static constexpr uint32_t kGrid = 32;

  // Which source mip is read and how it is cut into tiles.
  struct Tiling {
    uint32_t mip = 0;
    uint32_t tileTexels = 1;  // per tile side
    uint32_t grid = 1;        // tiles per face side
  };
  static Tiling tiling(uint32_t sourceSize, uint32_t mipLevels);

  static Result<IrradianceCube> create(Context::State& state);

  // Writes mip 0 of `irradiance`; returns its new version. The pass object must outlive
  // the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture source, graph::Texture irradiance) const;

 private:
  vk::ComputeProgram gather_;
  vk::ComputeProgram convolve_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
