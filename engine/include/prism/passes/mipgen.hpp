// Mip chain of a 2D, array or cube RGBA32F texture (frame graph passes): one pass per
// level, each reading only mip i-1 and writing only mip i, so the graph places one
// narrow barrier per step.
#pragma once

#include <memory>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::passes {

class MipChain {
 public:
  static Result<MipChain> create(Context& context);

  // Fills mips 1 .. mipLevels-1 from mip 0; returns the texture's final version.
  // The pass object (and the scene) must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture texture) const;

 private:
  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
