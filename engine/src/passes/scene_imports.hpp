// A scene view's buffers as read-only imports of one pass, read where the forward and
// capture shaders read them.
#pragma once

#include "prism/graph/frame_graph.hpp"
#include "prism/passes/scene_view.hpp"

namespace prism::passes {

struct SceneBuffers {
  graph::Buffer vertices, indices, materials, drawTransforms, lights;
};

// Imports (in their states) and reads the scene's buffers and images in the pass `b`
// declares. Capture reads no transforms or lights (withLighting false).
SceneBuffers readSceneBuffers(graph::Builder& b, const SceneView& scene, bool withLighting);

}  // namespace prism::passes
