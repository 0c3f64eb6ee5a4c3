#include "passes/fill_pattern.hpp"

#include "try.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"

namespace prism::passes {

std::array<uint32_t, 4> fillPatternTexel(uint32_t x, uint32_t y, uint32_t seed) {
  return {x, y, x ^ y ^ seed, x * 65599u + y * 31u + seed};
}

Result<FillPattern> FillPattern::create(Context::State& state) {
  FillPattern pass;
  pass.state_ = &state;
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
                                             VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  PRISM_TRY_ASSIGN(pass.setLayout_,
                   vk::createDescriptorSetLayout(state, {&binding, 1}, "fill_pattern.set_layout", true));
  const VkDescriptorSetLayout setLayout = pass.setLayout_.get();
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(uint32_t)};
  PRISM_TRY_ASSIGN(pass.pipelineLayout_, vk::createPipelineLayout(state, {&setLayout, 1}, {&push, 1},
                                                                  "fill_pattern.pipeline_layout"));
  PRISM_TRY_ASSIGN(pass.pipeline_, vk::createComputePipeline(state, pass.pipelineLayout_.get(),
                                                             "fill_pattern.comp", "fill_pattern"));
  return pass;
}

void FillPattern::record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent, uint32_t seed) {
  const vk::Dispatch& vk = state_->vk;
  vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  vk::PushDescriptors().storageImage(0, target).push(*state_, commands, VK_PIPELINE_BIND_POINT_COMPUTE,
                                                     pipelineLayout_.get());
  vk.vkCmdPushConstants(commands, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(seed), &seed);
  vk.vkCmdDispatch(commands, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
}

}  // namespace prism::passes
