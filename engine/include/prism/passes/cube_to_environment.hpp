// Cube -> equirect or sphere-map image (frame graph pass), for exports and checks. The
// cube is sampled through its mip chain at the footprint of each output pixel; the
// target is a 2D RGBA32F texture (mip 0 written).
#pragma once

#include <memory>

#include "prism/passes/environment_to_cube.hpp"

namespace prism::passes {

class CubeToEnvironment {
 public:
  static Result<CubeToEnvironment> create(Context& context);

  // Returns the target's new version.
  // The pass object (and the scene) must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture cube, EnvironmentLayout layout,
                     graph::Texture target) const;

 private:
  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
