// Equirect or sphere-map image -> cube (frame graph pass); the cube (RGBA32F) gets mip 0
// of all six faces. Equirect: each cube texel is the exact solid-angle-weighted average
// of the source pixels it overlaps, so the cube's integral over the sphere is the
// source's (a sun of one pixel keeps its energy at any cube size); only the source's mip
// 0 is read. Sphere map: the source's mip chain (see MipChain) is sampled at the mip that
// matches each cube texel's footprint.
#pragma once

#include <memory>

#include <string>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::passes {

enum class EnvironmentLayout : uint32_t { Equirect = 0, SphereMap = 1 };  // see math/environment_mapping.hpp

// Why an image of `width` x `height` cannot hold `layout` (a sphere map must be square);
// empty when it can. Equirect takes any size (2:1 keeps texels square).
std::string layoutProblem(EnvironmentLayout layout, uint32_t width, uint32_t height);

class EnvironmentToCube {
 public:
  static Result<EnvironmentToCube> create(Context& context);

  // Returns the cube's new version.
  // The pass object (and the scene) must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture source, EnvironmentLayout layout,
                     graph::Texture cube) const;

 private:
  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
