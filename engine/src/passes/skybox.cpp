#include "prism/passes/skybox.hpp"

#include <cmath>

#include "passes/linear_sampler.hpp"
#include "passes/radiance_targets.hpp"
#include "prism/passes/forward.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"
#include "vk/resources.hpp"

namespace prism::passes {
namespace {

struct SkyboxPush {
  glm::mat4 inverseViewProjection;
  glm::vec4 eyeLod;
  glm::vec4 sunDisc{0.0f, 0.0f, 0.0f, 2.0f};  // w > 1: no sun
  glm::vec4 sunRadiance{0.0f};  // w: what the cube's texels are multiplied by (pre-exposure / its scale)
};

}  // namespace

struct Skybox::Impl {
  vk::ContextState* state = nullptr;
  vk::DescriptorSetLayout setLayout;
  vk::PipelineLayout pipelineLayout;
  // By colour target (radiance_targets.hpp) x single-sampled, ForwardPass::kMsaaSamples;
  // made at first use (externally synchronized, as the Context).
  vk::Pipeline pipelines[3][2];
  vk::Sampler sampler;

  Result<VkPipeline> pipeline(uint32_t colorTarget, bool multisampled) {
    vk::Pipeline& made = pipelines[colorTarget][multisampled ? 1 : 0];
    if (made.get() != VK_NULL_HANDLE) return made.get();
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "skybox.vert";
    desc.fragmentShader = "skybox.frag";
    desc.colorFormats = {radianceTargetFormat(colorTarget)};
    desc.depthFormat = ForwardPass::kDepthFormat;
    desc.depthTest = true;  // LESS_OR_EQUAL against the cleared 1.0
    desc.fragmentConstants = {colorTarget};
    if (multisampled) desc.samples = VkSampleCountFlagBits(ForwardPass::kMsaaSamples);
    PRISM_TRY_ASSIGN(made, vk::createGraphicsPipeline(*state, pipelineLayout.get(), desc,
                                                      std::string("skybox") + radianceTargetSuffix(colorTarget) +
                                                          (multisampled ? ".msaa4" : "")));
    return made.get();
  }
};

Result<Skybox> Skybox::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  Skybox pass;
  pass.impl_ = std::make_shared<Impl>();
  pass.impl_->state = &state;
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  PRISM_TRY_ASSIGN(pass.impl_->setLayout,
                   vk::createDescriptorSetLayout(state, {&binding, 1}, "skybox.set_layout", true));
  const VkDescriptorSetLayout setLayout = pass.impl_->setLayout.get();
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(SkyboxPush)};
  PRISM_TRY_ASSIGN(pass.impl_->pipelineLayout,
                   vk::createPipelineLayout(state, {&setLayout, 1}, {&push, 1}, "skybox.pipeline_layout"));
  // Prism's own target, both sample counts, made now as before: no first-frame hitch.
  PRISM_TRY(pass.impl_->pipeline(0, false));
  PRISM_TRY(pass.impl_->pipeline(0, true));
  PRISM_TRY_ASSIGN(pass.impl_->sampler, createLinearSampler(state, false, "skybox.sampler"));
  return pass;
}

Skybox::Targets Skybox::add(graph::FrameGraph& graph, graph::Texture cube, graph::Texture color,
                            graph::Texture depth, const SkyboxSettings& settings) const {
  struct Data {
    graph::Texture cube, color, depth, resolved;
  };
  SkyboxPush push{glm::inverse(settings.camera.viewProjection()),
                  glm::vec4(settings.camera.eye, settings.lod)};
  if (settings.sun && settings.sun->angularRadius > 0.0f) {
    push.sunDisc = glm::vec4(settings.sun->direction, std::cos(settings.sun->angularRadius));
    push.sunRadiance = glm::vec4(settings.sun->discRadiance() * settings.preExposure, 0.0f);
  }
  push.sunRadiance.w = settings.preExposure / settings.cubeScale;
  const graph::TextureDesc target = graph.textureDesc(color);
  // Made before the pass is declared: its execute lambda keeps the handle.
  std::string problem = radianceTargetProblem(target.format);
  VkPipeline pipeline = VK_NULL_HANDLE;
  if (problem.empty()) {
    if (auto made = impl_->pipeline(*radianceTargetCode(target.format), target.samples > 1); made) {
      pipeline = *made;
    } else {
      problem = made.error().message;
    }
  }
  const Data& data = graph.addPass<Data>(
      "skybox",
      [&](graph::Builder& b, Data& d) {
        if (!(settings.lod >= 0.0f) || !std::isfinite(settings.lod)) b.fail("lod must be finite and >= 0");
        if (!(push.sunRadiance.w > 0.0f) || !std::isfinite(push.sunRadiance.w))
          b.fail("preExposure and cubeScale must be finite and above 0");
        if (target.samples != 1 && target.samples != ForwardPass::kMsaaSamples)
          b.fail(std::to_string(target.samples) + " samples: expected 1 or " +
                 std::to_string(ForwardPass::kMsaaSamples));
        if (!problem.empty()) b.fail(problem);
        d.cube = b.read(cube, graph::Access::SampledFragment);
        d.color = b.colorAttachment(color);
        d.depth = b.depthAttachment(depth, {graph::AttachmentLoad::Preserve});
        if (target.samples > 1 && settings.resolve) {
          d.resolved = b.resolveAttachment(
              d.color, b.create("skybox.resolved",
                                graph::TextureDesc::image2D(target.format, target.width, target.height)));
        }
      },
      [this, push, target, pipeline](const Data& d, graph::PassContext& pass) {
        const vk::Dispatch& vk = impl_->state->vk;
        const VkCommandBuffer commands = pass.commands();
        const VkViewport viewport{0, 0, float(target.width), float(target.height), 0, 1};
        const VkRect2D scissor{{0, 0}, {target.width, target.height}};
        vk.vkCmdSetViewport(commands, 0, 1, &viewport);
        vk.vkCmdSetScissor(commands, 0, 1, &scissor);
        vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vk::PushDescriptors()
            .sampledImage(0, pass.view(d.cube, {}, VK_IMAGE_VIEW_TYPE_CUBE), impl_->sampler.get())
            .push(*impl_->state, commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipelineLayout.get());
        vk.vkCmdPushConstants(commands, impl_->pipelineLayout.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                              sizeof(push), &push);
        vk.vkCmdDraw(commands, 3, 1, 0, 0);
      });
  return {data.resolved.valid() ? data.resolved : data.color, data.depth};
}

}  // namespace prism::passes
