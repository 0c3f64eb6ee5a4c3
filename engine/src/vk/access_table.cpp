// The one access table: every access -> {stage2, access2, layout, usage, format
// feature}. Keep it complete: tests walk every Access value. Depth uses the combined
// depth-stencil layouts, which need no separateDepthStencilLayouts feature.
#include "prism/access.hpp"

#include <array>

namespace prism {
namespace {

constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
// Every graphics shader stage a buffer read may come from (displacement reads the frame
// constants in the tessellation stages).
constexpr VkPipelineStageFlags2 kGraphicsShaders =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_TESSELLATION_CONTROL_SHADER_BIT |
    VK_PIPELINE_STAGE_2_TESSELLATION_EVALUATION_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;

constexpr AccessInfo image(const char* name, VkPipelineStageFlags2 stage, VkAccessFlags2 access,
                           VkImageLayout layout, bool writes, VkImageUsageFlags usage,
                           VkFormatFeatureFlags feature) {
  return {name, stage, access, layout, writes, true, false, usage, 0, feature};
}

constexpr AccessInfo buffer(const char* name, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool writes,
                            VkBufferUsageFlags usage) {
  return {name, stage, access, VK_IMAGE_LAYOUT_UNDEFINED, writes, false, true, 0, usage, 0};
}

constexpr std::array<AccessInfo, size_t(Access::Count)> kTable = {{
    image("SampledFragment", VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, VK_IMAGE_USAGE_SAMPLED_BIT,
          VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
    image("SampledCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, VK_IMAGE_USAGE_SAMPLED_BIT,
          VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
    image("SampledGraphics", kGraphicsShaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, VK_IMAGE_USAGE_SAMPLED_BIT,
          VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
    image("StorageReadCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
          VK_IMAGE_LAYOUT_GENERAL, false, VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT),
    image("StorageWriteCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
          VK_IMAGE_LAYOUT_GENERAL, true, VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT),
    image("StorageReadWriteCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
          VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,
          true, VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT),
    image("StorageReadFragment", VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
          VK_IMAGE_LAYOUT_GENERAL, false, VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT),
    image("ColorAttachmentWrite", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
          VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT),
    image("DepthAttachmentWrite", kFragmentTests,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
          VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT),
    image("DepthAttachmentRead", kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
          VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
          VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT),
    {"TransferSrc", VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false, true, true, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
     VK_BUFFER_USAGE_TRANSFER_SRC_BIT, VK_FORMAT_FEATURE_TRANSFER_SRC_BIT},
    {"TransferDst", VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true, true, true, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
     VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_FORMAT_FEATURE_TRANSFER_DST_BIT},
    buffer("VertexBuffer", VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
           VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, false, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
    buffer("IndexBuffer", VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT, false,
           VK_BUFFER_USAGE_INDEX_BUFFER_BIT),
    buffer("IndirectBuffer", VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
           false, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT),
    buffer("UniformCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_UNIFORM_READ_BIT, false,
           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
    buffer("UniformGraphics", kGraphicsShaders, VK_ACCESS_2_UNIFORM_READ_BIT, false,
           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
    buffer("StorageBufferReadCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
           VK_ACCESS_2_SHADER_STORAGE_READ_BIT, false, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT),
    buffer("StorageBufferWriteCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT),
    buffer("StorageBufferReadWriteCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
           VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true,
           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT),
    buffer("StorageBufferReadGraphics", kGraphicsShaders, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, false,
           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT),
}};

}  // namespace

const AccessInfo& accessInfo(Access access) { return kTable[size_t(access)]; }

}  // namespace prism
