#include "prism/passes/tonemap.hpp"

#include <cmath>
#include <string>

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"
#include "vk/resources.hpp"

namespace prism::passes {
namespace {

struct TonemapPush {
  float exposureScale;
  uint32_t mapping;
};

}  // namespace

struct TonemapPass::Impl {
  vk::ContextState* state = nullptr;
  vk::DescriptorSetLayout setLayout;
  vk::PipelineLayout pipelineLayout;
  vk::Pipeline display, linear;
  vk::Sampler sampler;
};

Result<TonemapPass> TonemapPass::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  TonemapPass pass;
  pass.impl_ = std::make_shared<Impl>();
  pass.impl_->state = &state;
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  PRISM_TRY_ASSIGN(pass.impl_->setLayout,
                   vk::createDescriptorSetLayout(state, {&binding, 1}, "tonemap.set_layout", true));
  const VkDescriptorSetLayout setLayout = pass.impl_->setLayout.get();
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(TonemapPush)};
  PRISM_TRY_ASSIGN(pass.impl_->pipelineLayout,
                   vk::createPipelineLayout(state, {&setLayout, 1}, {&push, 1}, "tonemap.pipeline_layout"));
  vk::GraphicsPipelineDesc desc;
  desc.vertexShader = "fullscreen.vert";
  desc.fragmentShader = "tonemap.frag";
  desc.colorFormats = {kDisplayFormat};
  PRISM_TRY_ASSIGN(pass.impl_->display, vk::createGraphicsPipeline(state, pass.impl_->pipelineLayout.get(),
                                                                   desc, "tonemap.display"));
  desc.colorFormats = {kLinearFormat};
  PRISM_TRY_ASSIGN(pass.impl_->linear, vk::createGraphicsPipeline(state, pass.impl_->pipelineLayout.get(),
                                                                  desc, "tonemap.linear"));
  PRISM_TRY_ASSIGN(pass.impl_->sampler, createLinearSampler(state, false, "tonemap.sampler"));
  return pass;
}

graph::Texture TonemapPass::add(graph::FrameGraph& graph, graph::Texture hdr, graph::Texture output,
                                const TonemapSettings& settings) const {
  struct Data {
    graph::Texture hdr, output;
  };
  const graph::TextureDesc in = graph.textureDesc(hdr), out = graph.textureDesc(output);
  const TonemapPush push{std::exp2(settings.exposure), uint32_t(settings.mapping)};
  const VkPipeline pipeline = out.format == kDisplayFormat ? impl_->display.get() : impl_->linear.get();
  return graph
      .addPass<Data>(
          "tonemap",
          [&](graph::Builder& b, Data& d) {
            if (out.format != kDisplayFormat && out.format != kLinearFormat)
              b.fail("output format " + std::to_string(out.format) + ": expected R8G8B8A8_SRGB or RGBA16F");
            if (in.width != out.width || in.height != out.height)
              b.fail("output size differs from the input's");
            if (!std::isfinite(settings.exposure) || std::abs(settings.exposure) > 64.0f)
              b.fail("exposure " + std::to_string(settings.exposure) +
                     " EV: expected a finite value within +-64");
            d.hdr = b.read(hdr, graph::Access::SampledFragment, graph::Subresource::mip(0));
            d.output = b.colorAttachment(output, {graph::AttachmentLoad::Discard, {}});
          },
          [this, push, pipeline, out](const Data& d, graph::PassContext& pass) {
            const vk::Dispatch& vk = impl_->state->vk;
            const VkCommandBuffer commands = pass.commands();
            const VkViewport viewport{0, 0, float(out.width), float(out.height), 0, 1};
            const VkRect2D scissor{{0, 0}, {out.width, out.height}};
            vk.vkCmdSetViewport(commands, 0, 1, &viewport);
            vk.vkCmdSetScissor(commands, 0, 1, &scissor);
            vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            vk::PushDescriptors()
                .sampledImage(0, pass.view(d.hdr, graph::Subresource::mip(0)), impl_->sampler.get())
                .push(*impl_->state, commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipelineLayout.get());
            vk.vkCmdPushConstants(commands, impl_->pipelineLayout.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                  sizeof(push), &push);
            vk.vkCmdDraw(commands, 3, 1, 0, 0);
          })
      .output;
}

}  // namespace prism::passes
