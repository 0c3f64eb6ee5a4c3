// The environment as background (frame graph pass "skybox"): after the forward pass, a
// far-plane triangle depth-tested against its depth fills every pixel no geometry covered
// with the cube seen along the pixel's view ray.
#pragma once

#include <memory>
#include <optional>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/math/view_camera.hpp"

namespace prism::passes {

struct SkyboxSettings {
  math::ViewCamera camera;
  float lod = 0.0f;     // > 0 blurs: mip `lod` of the cube (of the specular chain: roughness lod / last mip)
  bool resolve = true;  // multisampled targets: resolve them (false: a later pass will)
  // A sun taken out of the environment (extractSun) is drawn back as its disc, of uniform
  // radiance: its illuminance over the disc's solid angle.
  std::optional<SunLight> sun;
  float preExposure = 1.0f;  // as ForwardSettings::preExposure: radiance is written x this
  float cubeScale = 1.0f;    // the scale `cube` stores radiance at (ProbeLighting::scale)
};

class Skybox {
 public:
  static Result<Skybox> create(Context& context);

  // Draws into `color` (RGBA32F, RGBA16F or B10G11R11: ForwardSettings::colorFormat) where
  // `depth` (D32) is still at the far plane; returns
  // their new versions. Multisampled targets (the forward pass's with MSAA) are resolved
  // (unless settings.resolve is false): `color` is then a new single-sampled texture. The pass object must
  // outlive the graph's execution.
  struct Targets {
    graph::Texture color, depth;
  };
  Targets add(graph::FrameGraph& graph, graph::Texture cube, graph::Texture color, graph::Texture depth,
              const SkyboxSettings& settings) const;

 private:
  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
