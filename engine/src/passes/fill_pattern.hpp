// The foundation's smoke compute pass: writes prismPattern() (shaders/common/pattern.glsl)
// into an RGBA32_UINT storage image. Tests use it to prove dispatch, storage writes and
// readback bit-exact; the graph tests use it as a producer.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>

#include "prism/context.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

// The CPU side of prismPattern(): what texel (x, y) must hold.
std::array<uint32_t, 4> fillPatternTexel(uint32_t x, uint32_t y, uint32_t seed);

class FillPattern {
 public:
  static Result<FillPattern> create(vk::ContextState& state);

  // Records the fill; `target` must be an RGBA32_UINT storage view in GENERAL layout.
  void record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent, uint32_t seed) const;

 private:
  vk::ComputeProgram program_;
};

}  // namespace prism::passes
