// Prism's own textures for the slots a material leaves empty (MaterialTextures views of
// VK_NULL_HANDLE): a white texel (base colour, metallic-roughness, occlusion, emissive,
// specular, light map, specular colour, transmission, thickness, height), a flat normal
// (0.5, 0.5, 1) and a white 1^3 volume. A host's untextured material needs no textures
// of its own. Each pass that draws materials holds a set, cleared on the GPU by the first
// frame that draws (a pass recording into that frame's commands: a host context never
// submits on its own).
#pragma once

#include <memory>
#include <string>

#include "prism/graph/frame_graph.hpp"
#include "prism/passes/scene_view.hpp"
#include "vk/context_state.hpp"

namespace prism::passes {

class DefaultTextures {
 public:
  static Result<DefaultTextures> create(vk::ContextState& state, const std::string& name);

  // `textures` with every empty slot filled.
  MaterialTextures fill(const MaterialTextures& textures) const;
  // Until a frame has cleared them: pass "<name>.defaults" (a side effect), which does. The
  // set must outlive the graph's execution.
  void addInitialization(graph::FrameGraph& graph) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
