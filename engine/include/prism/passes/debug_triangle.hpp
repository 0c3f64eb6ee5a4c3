// The foundation's smoke graphics pass: one colour-interpolated triangle drawn with
// dynamic rendering over a cleared target. Proves the graphics path end to end.
#pragma once

#include <vulkan/vulkan.h>

#include <array>

#include "prism/context.hpp"
#include "prism/image.hpp"

namespace prism::passes {

struct TriangleCorners {
  std::array<float, 2> corners[3];  // clip-space x, y (Vulkan: +y points down the image)
};
constexpr TriangleCorners kSmokeCorners{{{-0.8f, -0.7f}, {0.75f, -0.2f}, {-0.3f, 0.85f}}};
constexpr std::array<float, 4> kSmokeClear = {0.02f, 0.03f, 0.05f, 1.0f};

// Headless contexts only: draws into a fresh RGBA8 target, submits, and reads it back (UNORM
// values as linear floats).
Result<ImageRgba32f> drawDebugTriangle(Context& context, VkExtent2D extent,
                                       const TriangleCorners& corners = kSmokeCorners,
                                       const std::array<float, 4>& clear = kSmokeClear);

}  // namespace prism::passes
