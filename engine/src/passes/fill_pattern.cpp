#include "passes/fill_pattern.hpp"

#include "prism/try.hpp"

namespace prism::passes {

std::array<uint32_t, 4> fillPatternTexel(uint32_t x, uint32_t y, uint32_t seed) {
  return {x, y, x ^ y ^ seed, x * 65599u + y * 31u + seed};
}

Result<FillPattern> FillPattern::create(vk::ContextState& state) {
  FillPattern pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.program_, vk::ComputeProgram::create(state, "fill_pattern.comp", bindings,
                                                             sizeof(uint32_t), "fill_pattern"));
  return pass;
}

void FillPattern::record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent,
                         uint32_t seed) const {
  program_.bind(commands, vk::PushDescriptors().storageImage(0, target), &seed);
  program_.dispatch(commands, vk::groupsFor(extent.width, 8), vk::groupsFor(extent.height, 8), 1);
}

}  // namespace prism::passes
