// Exposure and display mapping (frame graph pass "tonemap"): the forward pass's linear
// radiance to an output image, either 8-bit sRGB for display (the format encodes on
// store) or RGBA32F (with Tonemap::None: linear radiance x exposure, for numeric
// comparisons). math/tonemap.hpp holds the CPU references of the operators.
#pragma once

#include <memory>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/math/tonemap.hpp"

namespace prism::passes {

struct TonemapSettings {
  float exposure = 0.0f;  // EV: radiance is scaled by 2^exposure first
  math::Tonemap mapping = math::Tonemap::Aces;
};

class TonemapPass {
 public:
  static constexpr VkFormat kDisplayFormat = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat kLinearFormat = graph::kRadianceFormat;

  static Result<TonemapPass> create(Context& context);

  // Writes mip 0 of `output` (kDisplayFormat or kLinearFormat, the size of `hdr`); returns
  // its new version. The pass object must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture hdr, graph::Texture output,
                     const TonemapSettings& settings) const;

 private:
  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
