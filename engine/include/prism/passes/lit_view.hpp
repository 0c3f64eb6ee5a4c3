// One lit view of a scene, start to finish, as frame graph passes: the forward pass, the
// sky behind it, the alpha-blended draws over the sky (resolving MSAA), and the tonemap
// into the host's or the tool's output image. prism-render, prism-viewer and host-embed
// all draw through it.
#pragma once

#include <optional>

#include "prism/graph/frame_graph.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/passes/forward.hpp"
#include "prism/passes/probe_lighting.hpp"
#include "prism/passes/scene_view.hpp"
#include "prism/passes/skybox.hpp"
#include "prism/passes/tonemap.hpp"

namespace prism::passes {

// The passes a view is drawn with, made once (each outlives the graphs it is added to).
struct LitViewPasses {
  const ForwardPass& forward;
  const Skybox& skybox;
  const TonemapPass& tonemap;
};

struct LitViewSettings {
  // The view's camera, shading and colour target. Its clearColor is not used: the sky
  // fills every pixel the scene leaves.
  ForwardSettings forward;
  float skyboxLod = 0.0f;              // as SkyboxSettings::lod
  std::optional<SunLight> skyboxSun;   // a sun taken out of the environment, drawn as its disc
  // Applied to radiance itself: forward.preExposure is taken back out first.
  TonemapSettings tonemap;
};

// Draws `scene` lit by `lighting` into `output` (any TonemapPass format, its size the
// view's) and returns output's new version. `depth` is the depth target (D32, the
// output's size and forward.samples), kept from an earlier pass when
// settings.forward.clearDepth is false; invalid, a transient.
graph::Texture addLitView(graph::FrameGraph& graph, const LitViewPasses& passes, const SceneView& scene,
                          const ProbeLighting& lighting, const LitViewSettings& settings, graph::Texture output,
                          graph::Texture depth = {});

}  // namespace prism::passes
