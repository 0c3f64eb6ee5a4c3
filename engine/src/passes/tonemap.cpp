#include "prism/passes/tonemap.hpp"

#include <cmath>
#include <iterator>
#include <string>

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/formats.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"
#include "vk/resources.hpp"

namespace prism::passes {
namespace {

struct TonemapPush {
  float exposureScale;
  uint32_t mapping;
};

// The output formats, and whether the shader applies the sRGB curve (tonemap.frag's
// kEncodeSrgb): UNORM display formats yes, SRGB formats encode in hardware, floats stay linear.
struct Output {
  VkFormat format;
  bool encodeInShader;
};
constexpr Output kOutputs[] = {
    {VK_FORMAT_R8G8B8A8_SRGB, false},           {VK_FORMAT_B8G8R8A8_SRGB, false},
    {VK_FORMAT_R8G8B8A8_UNORM, true},           {VK_FORMAT_B8G8R8A8_UNORM, true},
    {VK_FORMAT_A2B10G10R10_UNORM_PACK32, true}, {VK_FORMAT_R16G16B16A16_SFLOAT, false},
    {VK_FORMAT_B10G11R11_UFLOAT_PACK32, false}, {VK_FORMAT_R32G32B32A32_SFLOAT, false}};
constexpr size_t kOutputCount = std::size(kOutputs);

// Which output `format` is, or kOutputCount.
size_t outputOf(VkFormat format) {
  for (size_t i = 0; i < kOutputCount; ++i)
    if (kOutputs[i].format == format) return i;
  return kOutputCount;
}

std::string outputProblem(VkFormat format) {
  if (outputOf(format) < kOutputCount) return {};
  std::string accepted;
  for (size_t i = 0; i < kOutputCount; ++i)
    accepted += (i == 0 ? "" : i + 1 == kOutputCount ? " or " : ", ") + vk::formatName(kOutputs[i].format);
  return "output format " + vk::formatName(format) + ": expected " + accepted;
}

}  // namespace

struct TonemapPass::Impl {
  vk::ContextState* state = nullptr;
  vk::DescriptorSetLayout setLayout;
  vk::PipelineLayout pipelineLayout;
  vk::Pipeline pipelines[kOutputCount];  // made at first use (externally synchronized, as the Context)
  vk::Sampler sampler;

  Result<VkPipeline> pipeline(size_t output) {
    vk::Pipeline& made = pipelines[output];
    if (made.get() != VK_NULL_HANDLE) return made.get();
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = "tonemap.frag";
    desc.colorFormats = {kOutputs[output].format};
    desc.fragmentConstants = {kOutputs[output].encodeInShader ? 1u : 0u};
    PRISM_TRY_ASSIGN(made, vk::createGraphicsPipeline(*state, pipelineLayout.get(), desc,
                                                      "tonemap." + vk::formatName(kOutputs[output].format)));
    return made.get();
  }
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
  // Prism's own outputs, made now as before: no first-frame hitch for the tools.
  PRISM_TRY(pass.impl_->pipeline(outputOf(kDisplayFormat)));
  PRISM_TRY(pass.impl_->pipeline(outputOf(kLinearFormat)));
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
  // Made before the pass is declared: its execute lambda keeps the handle.
  std::string problem = outputProblem(out.format);
  VkPipeline pipeline = VK_NULL_HANDLE;
  if (problem.empty()) {
    if (auto made = impl_->pipeline(outputOf(out.format)); made) {
      pipeline = *made;
    } else {
      problem = made.error().message;
    }
  }
  return graph
      .addPass<Data>(
          "tonemap",
          [&](graph::Builder& b, Data& d) {
            if (!problem.empty()) b.fail(problem);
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
