// Exposure and display mapping (frame graph pass "tonemap"): the forward pass's linear
// radiance to an output image of the formats hosts present and Prism's tools write:
// - R8G8B8A8 and B8G8R8A8 SRGB: the format encodes sRGB on store (hardware);
// - R8G8B8A8 and B8G8R8A8 UNORM, A2B10G10R10_UNORM_PACK32: the shader applies the sRGB
//   curve (a swapchain of these shows what it is given);
// - R16G16B16A16_SFLOAT, B10G11R11_UFLOAT_PACK32, R32G32B32A32_SFLOAT: linear (with
//   Tonemap::None: radiance x exposure, for numeric comparisons and HDR hosts).
// Either sRGB path writes 0.18 as 118. math/tonemap.hpp holds the CPU references.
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
  static constexpr VkFormat kDisplayFormat = VK_FORMAT_R8G8B8A8_SRGB;  // Prism's tools' PNGs
  static constexpr VkFormat kLinearFormat = graph::kRadianceFormat;

  static Result<TonemapPass> create(Context& context);

  // Writes mip 0 of `output` (any format above, the size of `hdr`); returns its new
  // version. A pipeline per output format, made the first time a frame meets it. The pass
  // object must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, graph::Texture hdr, graph::Texture output,
                     const TonemapSettings& settings) const;

 private:
  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
