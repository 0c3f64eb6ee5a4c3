// SH9 projection of a cube on the GPU (frame graph passes): solid-angle-weighted sums of
// L Y_lm over every texel of mip 0, reduced in two steps (8x8 blocks, then one group).
// Output: a buffer of 9 vec4 (rgb = coefficient, order as math/sh9.hpp).
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class IrradianceSh {
 public:
  static constexpr VkDeviceSize kCoefficientBytes = 9 * 4 * sizeof(float);

  static Result<IrradianceSh> create(vk::ContextState& state);

  // Projects `cube` (RGBA32F, mip 0) into `coefficients` (at least kCoefficientBytes);
  // returns the buffer's new version. The pass object must outlive the graph's execution.
  graph::Buffer add(graph::FrameGraph& graph, graph::Texture cube, graph::Buffer coefficients) const;

 private:
  vk::ComputeProgram project_;
  vk::ComputeProgram reduce_;
  vk::Sampler sampler_;  // texelFetch does not filter, but the descriptor needs one
};

}  // namespace prism::passes
