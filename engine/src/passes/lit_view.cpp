#include "prism/passes/lit_view.hpp"

#include <algorithm>
#include <cmath>

namespace prism::passes {

graph::Texture addLitView(graph::FrameGraph& graph, const LitViewPasses& passes, const SceneView& scene,
                          const ProbeLighting& lighting, const LitViewSettings& settings, graph::Texture output,
                          graph::Texture depth) {
  const graph::TextureDesc outputDesc = graph.textureDesc(output);
  ForwardSettings forward = settings.forward;
  forward.clearColor.reset();  // the sky fills every pixel the scene leaves
  const uint32_t samples = forward.samples == ForwardPass::kMsaaSamples ? ForwardPass::kMsaaSamples : 1;
  if (!depth.valid()) {
    depth = graph.create("view.depth", graph::TextureDesc::multisampled2D(ForwardPass::kDepthFormat, outputDesc.width,
                                                                           outputDesc.height, samples));
  }
  const graph::Texture color = graph.create(
      "view.hdr", graph::TextureDesc::multisampled2D(forward.colorFormat, outputDesc.width, outputDesc.height, samples));
  const ForwardPass::Targets drawn = passes.forward.add(graph, scene, lighting, forward, color, depth);
  // Blended draws go over the sky and resolve the targets; without them the sky resolves.
  const bool blended = std::any_of(scene.draws.begin(), scene.draws.end(), [&](const Draw& draw) {
    return scene.info(draw.material).alphaMode == AlphaMode::Blend;
  });
  const Skybox::Targets sky = passes.skybox.add(
      graph, lighting.specular, drawn.color, drawn.depth,
      {forward.camera, settings.skyboxLod, !blended, settings.skyboxSun, forward.preExposure, lighting.scale});
  const ForwardPass::Targets composed =
      passes.forward.addBlended(graph, scene, lighting, forward, {sky.color, sky.depth, drawn.frame, drawn.localProbes},
                                true);
  TonemapSettings tonemap = settings.tonemap;
  tonemap.exposure -= std::log2(forward.preExposure);
  return passes.tonemap.add(graph, composed.color, output, tonemap);
}

}  // namespace prism::passes
