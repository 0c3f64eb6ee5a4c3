#include "prism/passes/debug_triangle.hpp"

#include "prism/try.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"

namespace prism::passes {
namespace {

// The pipeline, recorded over a cleared target.
class DebugTriangle {
 public:
  static Result<DebugTriangle> create(vk::ContextState& state, VkFormat colorFormat);

  // Clears `target` (COLOR_ATTACHMENT_OPTIMAL) to `clear` and draws the triangle.
  void record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent, const TriangleCorners& corners,
              const std::array<float, 4>& clear);

 private:
  vk::ContextState* state_ = nullptr;
  vk::PipelineLayout pipelineLayout_;
  vk::Pipeline pipeline_;
};

struct PushConstants {
  float corners[3][4];  // std430 vec4 per corner
};

Result<DebugTriangle> DebugTriangle::create(vk::ContextState& state, VkFormat colorFormat) {
  DebugTriangle pass;
  pass.state_ = &state;
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(PushConstants)};
  PRISM_TRY_ASSIGN(pass.pipelineLayout_,
                   vk::createPipelineLayout(state, {}, {&push, 1}, "debug_triangle.pipeline_layout"));
  vk::GraphicsPipelineDesc desc;
  desc.vertexShader = "triangle.vert";
  desc.fragmentShader = "triangle.frag";
  desc.colorFormats = {colorFormat};
  PRISM_TRY_ASSIGN(pass.pipeline_,
                   vk::createGraphicsPipeline(state, pass.pipelineLayout_.get(), desc, "debug_triangle"));
  return pass;
}

void DebugTriangle::record(VkCommandBuffer commands, VkImageView target, VkExtent2D extent,
                           const TriangleCorners& corners, const std::array<float, 4>& clear) {
  const vk::Dispatch& vk = state_->vk;
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = target;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{clear[0], clear[1], clear[2], clear[3]}};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;

  PushConstants push{};
  for (int i = 0; i < 3; ++i) {
    push.corners[i][0] = corners.corners[i][0];
    push.corners[i][1] = corners.corners[i][1];
  }
  const VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
  const VkRect2D scissor{{0, 0}, extent};

  vk.vkCmdBeginRendering(commands, &rendering);
  vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  vk.vkCmdSetViewport(commands, 0, 1, &viewport);
  vk.vkCmdSetScissor(commands, 0, 1, &scissor);
  vk.vkCmdPushConstants(commands, pipelineLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
  vk.vkCmdDraw(commands, 3, 1, 0, 0);
  vk.vkCmdEndRendering(commands);
}

}  // namespace

Result<ImageRgba32f> drawDebugTriangle(Context& context, VkExtent2D extent, const TriangleCorners& corners,
                                       const std::array<float, 4>& clear) {
  vk::ContextState& state = vk::stateOf(context);
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R8G8B8A8_UNORM;
  desc.extent = {extent.width, extent.height, 1};
  desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  PRISM_TRY_ASSIGN(vk::Image target, vk::createImage(state, desc, "debug_triangle.target"));
  PRISM_TRY_ASSIGN(vk::ImageView view, vk::createImageView(state, target, "debug_triangle.target.view"));
  PRISM_TRY_ASSIGN(DebugTriangle triangle, DebugTriangle::create(state, desc.format));
  const ResourceState attachment{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
  PRISM_TRY(vk::submitOneShot(state, "debug_triangle", [&](VkCommandBuffer commands) {
    vk::imageBarrier(state, commands, target.get(), vk::wholeRange(target), {}, attachment);
    triangle.record(commands, view.get(), extent, corners, clear);
  }));
  PRISM_TRY_ASSIGN(const std::vector<std::byte> texels, vk::readImage(state, target, 0, 0, attachment));
  ImageRgba32f image = ImageRgba32f::filled(extent.width, extent.height, 0, 0, 0, 0);
  for (size_t i = 0; i < texels.size(); ++i) image.pixels[i] = float(texels[i]) / 255.0f;
  return image;
}

}  // namespace prism::passes
