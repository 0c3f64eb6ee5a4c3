// The foundation's smoke graphics pass: one colour-interpolated triangle drawn with
// dynamic rendering over a cleared target. Proves the graphics path end to end.
#pragma once

#include <vulkan/vulkan.h>

#include <array>

#include "prism/context.hpp"
#include "prism/image.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

struct TriangleCorners {
  std::array<float, 2> corners[3];  // clip-space x, y (Vulkan: +y points down the image)
};
constexpr TriangleCorners kSmokeCorners{{{-0.8f, -0.7f}, {0.75f, -0.2f}, {-0.3f, 0.85f}}};
constexpr std::array<float, 4> kSmokeClear = {0.02f, 0.03f, 0.05f, 1.0f};

class DebugTriangle {
 public:
  static Result<DebugTriangle> create(vk::ContextState& state, VkFormat colorFormat);

  // Clears `target` (COLOR_ATTACHMENT_OPTIMAL) to `clear` and draws the triangle.
  void record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent, const TriangleCorners& corners,
              const std::array<float, 4>& clear);

 private:
  vk::ContextState* state_ = nullptr;
  vk::PipelineLayout pipelineLayout_;
  vk::Pipeline pipeline_;
};

// Headless only: draws into a fresh RGBA8 target, submits, and reads it back (UNORM
// values as linear floats).
Result<ImageRgba32f> drawDebugTriangle(vk::ContextState& state, VkExtent2D extent,
                                       const TriangleCorners& corners = kSmokeCorners,
                                       const std::array<float, 4>& clear = kSmokeClear);

}  // namespace prism::passes
