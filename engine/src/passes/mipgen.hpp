// Mip chain of a 2D, array or cube RGBA16F texture (frame graph passes): one pass per
// level, each reading only mip i-1 and writing only mip i, so the graph places one
// narrow barrier per step.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class MipChain {
 public:
  static Result<MipChain> create(vk::ContextState& state);

  // Fills mips 1 .. mipLevels-1 from mip 0; returns the texture's final version.
  // The pass object (and the scene) must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture texture) const;

 private:
  vk::ComputeProgram program_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
