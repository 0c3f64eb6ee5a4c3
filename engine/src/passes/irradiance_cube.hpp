// Irradiance cube (frame graph pass) by direct cosine convolution of the source cube:
// E(n) = integral of L(d) max(0, n.d) dOmega, stored per texel (RGBA16F, default 32 x
// 32 per face). The convolution reads the first source mip no larger than
// kMaxSourceSize (the source needs its mip chain); a white furnace (L = 1) gives pi.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class IrradianceCube {
 public:
  static constexpr uint32_t kDefaultSize = 32;
  static constexpr uint32_t kMaxSourceSize = 64;

  static Result<IrradianceCube> create(Context::State& state);

  // The source mip the convolution reads for a source of `sourceSize` with `mipLevels`.
  static uint32_t sourceMip(uint32_t sourceSize, uint32_t mipLevels);

  // Writes mip 0 of `irradiance`; returns its new version. The pass object must outlive
  // the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture source, graph::Texture irradiance) const;

 private:
  vk::ComputeProgram program_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
