// The foundation's smoke graphics pass: one colour-interpolated triangle drawn with
// dynamic rendering over a cleared target. Proves the graphics path end to end.
#pragma once

#include <vulkan/vulkan.h>

#include <array>

#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

struct TriangleCorners {
  std::array<float, 2> corners[3];  // clip-space x, y (Vulkan: +y points down the image)
};

class DebugTriangle {
 public:
  static Result<DebugTriangle> create(Context::State& state, VkFormat colorFormat);

  // Clears `target` (COLOR_ATTACHMENT_OPTIMAL) to `clear` and draws the triangle.
  void record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent,
              const TriangleCorners& corners, const std::array<float, 4>& clear);

 private:
  Context::State* state_ = nullptr;
  vk::PipelineLayout pipelineLayout_;
  vk::Pipeline pipeline_;
};

}  // namespace prism::passes
