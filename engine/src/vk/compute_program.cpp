#include "vk/compute_program.hpp"

#include <string>
#include <vector>

#include "prism/try.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"

namespace prism::vk {

Result<ComputeProgram> ComputeProgram::create(vk::ContextState& state, std::string_view shader,
                                              std::span<const VkDescriptorType> bindings,
                                              uint32_t pushConstantBytes, std::string_view name) {
  ComputeProgram program;
  program.state_ = &state;
  program.pushConstantBytes_ = pushConstantBytes;
  std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
  for (uint32_t i = 0; i < bindings.size(); ++i) {
    layoutBindings.push_back({i, bindings[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  }
  const std::string base(name);
  PRISM_TRY_ASSIGN(program.setLayout_,
                   createDescriptorSetLayout(state, layoutBindings, base + ".set_layout", true));
  const VkDescriptorSetLayout setLayout = program.setLayout_.get();
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
  PRISM_TRY_ASSIGN(
      program.pipelineLayout_,
      createPipelineLayout(state, {&setLayout, 1},
                           pushConstantBytes ? std::span(&push, 1) : std::span<const VkPushConstantRange>(),
                           base + ".pipeline_layout"));
  PRISM_TRY_ASSIGN(program.pipeline_,
                   createComputePipeline(state, program.pipelineLayout_.get(), shader, name));
  return program;
}

void ComputeProgram::bind(VkCommandBuffer commands, const PushDescriptors& descriptors,
                          const void* pushConstants) const {
  state_->vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  descriptors.push(*state_, commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get());
  if (pushConstants != nullptr && pushConstantBytes_ > 0) {
    state_->vk.vkCmdPushConstants(commands, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                                  pushConstantBytes_, pushConstants);
  }
}

void ComputeProgram::dispatch(VkCommandBuffer commands, uint32_t x, uint32_t y, uint32_t z) const {
  state_->vk.vkCmdDispatch(commands, x, y, z);
}

}  // namespace prism::vk
