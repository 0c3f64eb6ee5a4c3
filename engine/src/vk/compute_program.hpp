// A compute shader with its push-descriptor set layout and push constants: what every
// compute pass of Prism is built from.
#pragma once

#include <span>
#include <string_view>

#include "prism/context.hpp"
#include "vk/push_descriptors.hpp"
#include "vk/resources.hpp"

namespace prism::vk {

class ComputeProgram {
 public:
  // `bindings`: descriptor types of bindings 0, 1, ... of set 0 (compute stage).
  static Result<ComputeProgram> create(vk::ContextState& state, std::string_view shader,
                                       std::span<const VkDescriptorType> bindings, uint32_t pushConstantBytes,
                                       std::string_view name);

  // Binds the pipeline, pushes `descriptors` and `pushConstants` (pushConstantBytes long).
  void bind(VkCommandBuffer commands, const PushDescriptors& descriptors,
            const void* pushConstants = nullptr) const;
  void dispatch(VkCommandBuffer commands, uint32_t x, uint32_t y, uint32_t z) const;

 private:
  vk::ContextState* state_ = nullptr;
  uint32_t pushConstantBytes_ = 0;
  DescriptorSetLayout setLayout_;
  PipelineLayout pipelineLayout_;
  Pipeline pipeline_;
};

// Work groups of `groupSize` covering `count` items.
inline uint32_t groupsFor(uint32_t count, uint32_t groupSize) { return (count + groupSize - 1) / groupSize; }

}  // namespace prism::vk
