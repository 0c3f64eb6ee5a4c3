#include "vk/pipelines.hpp"

#include <string>

#include "prism_shader_registry.hpp"
#include "vk/check.hpp"
#include "vk/context_state.hpp"
#include "vk/debug_names.hpp"

namespace prism::vk {
namespace {
std::string quoted(std::string_view kind, std::string_view name) {
  return std::string(kind) + " '" + std::string(name) + "'";
}
}  // namespace

Result<ShaderModule> createShaderModule(vk::ContextState& state, std::string_view shaderName) {
  const std::span<const uint32_t> words = shaders::find(shaderName);
  if (words.empty()) return Error{"shader '" + std::string(shaderName) + "' is not embedded in Prism"};
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = words.size_bytes();
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateShaderModule(state.device, &info, state.callbacks, &module),
                  "vkCreateShaderModule", quoted("shader", shaderName)));
  setName(state, module, shaderName);
  return ShaderModule(state, module);
}

Result<DescriptorSetLayout> createDescriptorSetLayout(vk::ContextState& state,
                                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                                      std::string_view name, bool push) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.flags = push ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR : 0;
  info.bindingCount = uint32_t(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateDescriptorSetLayout(state.device, &info, state.callbacks, &layout),
                  "vkCreateDescriptorSetLayout", quoted("layout", name)));
  setName(state, layout, name);
  return DescriptorSetLayout(state, layout);
}

Result<PipelineLayout> createPipelineLayout(vk::ContextState& state,
                                            std::span<const VkDescriptorSetLayout> setLayouts,
                                            std::span<const VkPushConstantRange> pushConstants,
                                            std::string_view name) {
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(setLayouts.size());
  info.pSetLayouts = setLayouts.data();
  info.pushConstantRangeCount = uint32_t(pushConstants.size());
  info.pPushConstantRanges = pushConstants.data();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreatePipelineLayout(state.device, &info, state.callbacks, &layout),
                  "vkCreatePipelineLayout", quoted("layout", name)));
  setName(state, layout, name);
  return PipelineLayout(state, layout);
}

Result<Pipeline> createComputePipeline(vk::ContextState& state, VkPipelineLayout layout,
                                       std::string_view shaderName, std::string_view name) {
  PRISM_TRY_ASSIGN(const ShaderModule module, createShaderModule(state, shaderName));
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.get();
  info.stage.pName = "main";
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateComputePipelines(state.device, state.pipelineCache, 1, &info,
                                                    state.callbacks, &pipeline),
                  "vkCreateComputePipelines", quoted("pipeline", name)));
  setName(state, pipeline, name);
  return Pipeline(state, pipeline);
}

Result<Pipeline> createGraphicsPipeline(vk::ContextState& state, VkPipelineLayout layout,
                                        const GraphicsPipelineDesc& desc, std::string_view name) {
  const bool tessellated = !desc.tessControlShader.empty();
  PRISM_TRY_ASSIGN(const ShaderModule vertex, createShaderModule(state, desc.vertexShader));
  PRISM_TRY_ASSIGN(const ShaderModule fragment, createShaderModule(state, desc.fragmentShader));
  ShaderModule control, evaluation;
  if (tessellated) {
    PRISM_TRY_ASSIGN(control, createShaderModule(state, desc.tessControlShader));
    PRISM_TRY_ASSIGN(evaluation, createShaderModule(state, desc.tessEvaluationShader));
  }
  VkPipelineShaderStageCreateInfo stages[4] = {};
  const std::pair<VkShaderStageFlagBits, VkShaderModule> modules[4] = {
      {VK_SHADER_STAGE_VERTEX_BIT, vertex.get()},
      {VK_SHADER_STAGE_FRAGMENT_BIT, fragment.get()},
      {VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT, control.get()},
      {VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, evaluation.get()}};
  const uint32_t stageCount = tessellated ? 4 : 2;
  for (uint32_t i = 0; i < stageCount; ++i) {
    stages[i] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stages[i].stage = modules[i].first;
    stages[i].module = modules[i].second;
    stages[i].pName = "main";
  }
  std::vector<VkSpecializationMapEntry> entries;
  for (uint32_t i = 0; i < desc.fragmentConstants.size(); ++i)
    entries.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
  const VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                            desc.fragmentConstants.size() * sizeof(uint32_t),
                                            desc.fragmentConstants.data()};
  if (!entries.empty()) stages[1].pSpecializationInfo = &specialization;

  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertexInput.vertexBindingDescriptionCount = uint32_t(desc.vertexBindings.size());
  vertexInput.pVertexBindingDescriptions = desc.vertexBindings.data();
  vertexInput.vertexAttributeDescriptionCount = uint32_t(desc.vertexAttributes.size());
  vertexInput.pVertexAttributeDescriptions = desc.vertexAttributes.data();
  VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  inputAssembly.topology = tessellated ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST : desc.topology;
  VkPipelineTessellationStateCreateInfo tessellation{
      VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO};
  tessellation.patchControlPoints = 3;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cullMode;
  raster.frontFace = desc.frontFace;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = desc.samples;
  multisample.alphaToCoverageEnable = desc.alphaToCoverage;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depthTest;
  depth.depthWriteEnable = desc.depthWrite;
  depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorFormats.size());
  for (auto& blend : blends) {
    blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                           VK_COLOR_COMPONENT_A_BIT;
    if (desc.alphaBlend) {
      blend.blendEnable = VK_TRUE;
      blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      blend.colorBlendOp = VK_BLEND_OP_ADD;
      blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      blend.alphaBlendOp = VK_BLEND_OP_ADD;
    }
  }
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = uint32_t(blends.size());
  blend.pAttachments = blends.data();
  const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                          VK_DYNAMIC_STATE_CULL_MODE};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = desc.dynamicCullMode ? 3 : 2;
  dynamic.pDynamicStates = dynamicStates;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(desc.colorFormats.size());
  rendering.pColorAttachmentFormats = desc.colorFormats.data();
  rendering.depthAttachmentFormat = desc.depthFormat;
  rendering.viewMask = desc.viewMask;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = stageCount;
  if (tessellated) info.pTessellationState = &tessellation;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &inputAssembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateGraphicsPipelines(state.device, state.pipelineCache, 1, &info,
                                                     state.callbacks, &pipeline),
                  "vkCreateGraphicsPipelines", quoted("pipeline", name)));
  setName(state, pipeline, name);
  return Pipeline(state, pipeline);
}

Result<DescriptorPool> createDescriptorPool(vk::ContextState& state, uint32_t maxSets,
                                            std::span<const VkDescriptorPoolSize> sizes,
                                            std::string_view name) {
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = maxSets;
  info.poolSizeCount = uint32_t(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateDescriptorPool(state.device, &info, state.callbacks, &pool),
                  "vkCreateDescriptorPool", quoted("pool", name)));
  setName(state, pool, name);
  return DescriptorPool(state, pool);
}

Result<VkDescriptorSet> allocateDescriptorSet(vk::ContextState& state, VkDescriptorPool pool,
                                              VkDescriptorSetLayout layout, std::string_view name) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkAllocateDescriptorSets(state.device, &info, &set), "vkAllocateDescriptorSets",
                  quoted("set", name)));
  setName(state, set, name);
  return set;
}

}  // namespace prism::vk
