// Shader modules from the embedded SPIR-V, descriptor and pipeline objects.
#pragma once

#include <vulkan/vulkan.h>

#include <span>
#include <string_view>
#include <vector>

#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::vk {

Result<ShaderModule> createShaderModule(vk::ContextState& state, std::string_view shaderName);

// `push`: a layout for vkCmdPushDescriptorSetKHR (what Prism's passes use).
Result<DescriptorSetLayout> createDescriptorSetLayout(vk::ContextState& state,
                                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                                      std::string_view name, bool push = false);

Result<PipelineLayout> createPipelineLayout(vk::ContextState& state,
                                            std::span<const VkDescriptorSetLayout> setLayouts,
                                            std::span<const VkPushConstantRange> pushConstants,
                                            std::string_view name);

Result<Pipeline> createComputePipeline(vk::ContextState& state, VkPipelineLayout layout,
                                       std::string_view shaderName, std::string_view name);

// A pipeline for dynamic rendering: viewport and scissor are dynamic state (and the cull
// mode, when dynamicCullMode).
struct GraphicsPipelineDesc {
  std::string_view vertexShader;
  std::string_view fragmentShader;
  // Both or neither: tessellation of 3-point patches (topology becomes PATCH_LIST).
  std::string_view tessControlShader;
  std::string_view tessEvaluationShader;
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depthTest = false;
  bool depthWrite = false;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the attachments'
  bool alphaToCoverage = false;                           // the first output's alpha becomes sample coverage
  bool alphaBlend = false;       // "over": rgb src.a src + (1 - src.a) dst, alpha src.a + (1 - src.a) dst
  bool dynamicCullMode = false;  // vkCmdSetCullMode (core in 1.3) picks it per draw
  uint32_t viewMask = 0;         // multiview: must match the rendering's
  // The fragment shader's specialization constants: constant_id i takes value i.
  std::vector<uint32_t> fragmentConstants;
  std::vector<VkVertexInputBindingDescription> vertexBindings;
  std::vector<VkVertexInputAttributeDescription> vertexAttributes;
};

Result<Pipeline> createGraphicsPipeline(vk::ContextState& state, VkPipelineLayout layout,
                                        const GraphicsPipelineDesc& desc, std::string_view name);

Result<DescriptorPool> createDescriptorPool(vk::ContextState& state, uint32_t maxSets,
                                            std::span<const VkDescriptorPoolSize> sizes,
                                            std::string_view name);
Result<VkDescriptorSet> allocateDescriptorSet(vk::ContextState& state, VkDescriptorPool pool,
                                              VkDescriptorSetLayout layout, std::string_view name);

}  // namespace prism::vk
