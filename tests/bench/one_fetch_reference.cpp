#include "one_fetch_reference.hpp"

#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "passes/linear_sampler.hpp"
#include "prism/passes/forward.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"

namespace prism::bench {

struct OneFetchReference::Impl {
  explicit Impl(Context& context) : resources(context) {}
  vk::ContextState* state = nullptr;
  graph::GraphResources resources;
  graph::TextureDesc cubeDesc;
  vk::Image cube;
  vk::DescriptorSetLayout setLayout;
  vk::PipelineLayout pipelineLayout;
  vk::Pipeline pipeline;
  vk::Sampler sampler;
};

Result<OneFetchReference> OneFetchReference::create(Context& context, const CubeRgba32f& environment) {
  vk::ContextState& state = vk::stateOf(context);
  OneFetchReference reference;
  reference.impl_ = std::make_shared<Impl>(context);
  Impl& impl = *reference.impl_;
  impl.state = &state;
  impl.resources.enableTimestamps(true);
  impl.cubeDesc = graph::TextureDesc::cube(graph::kRadianceFormat, environment.size, 1);
  PRISM_TRY_ASSIGN(impl.cube,
                   graph::createFloatTexture(state, impl.cubeDesc, environment.faces, "bench.one_fetch.environment"));
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  PRISM_TRY_ASSIGN(impl.setLayout,
                   vk::createDescriptorSetLayout(state, {&binding, 1}, "bench.one_fetch.set_layout", true));
  const VkDescriptorSetLayout setLayout = impl.setLayout.get();
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(glm::mat4)};
  PRISM_TRY_ASSIGN(impl.pipelineLayout,
                   vk::createPipelineLayout(state, {&setLayout, 1}, {&push, 1}, "bench.one_fetch.pipeline_layout"));
  vk::GraphicsPipelineDesc desc;
  desc.vertexShader = "fullscreen.vert";
  desc.fragmentShader = "bench_one_fetch.frag";
  desc.colorFormats = {passes::ForwardPass::kColorFormat};
  PRISM_TRY_ASSIGN(impl.pipeline,
                   vk::createGraphicsPipeline(state, impl.pipelineLayout.get(), desc, "bench.one_fetch"));
  PRISM_TRY_ASSIGN(impl.sampler, passes::createLinearSampler(state, false, "bench.one_fetch.sampler"));
  return reference;
}

Result<double> OneFetchReference::measure(const glm::mat4& inverseViewProjection, uint32_t width,
                                          uint32_t height) const {
  Impl& impl = *impl_;
  graph::FrameGraph graph;
  const graph::Texture imported = graph.importTexture("environment", graph::importRested(impl.cube, impl.cubeDesc));
  struct Data {
    graph::Texture environment, color;
  };
  graph.addPass<Data>(
      "reference.one_fetch",
      [&](graph::Builder& b, Data& d) {
        d.environment = b.read(imported, graph::Access::SampledFragment);
        d.color = b.colorAttachment(
            b.create("reference.color", graph::TextureDesc::image2D(passes::ForwardPass::kColorFormat, width, height)),
            {graph::AttachmentLoad::Discard});
        b.sideEffect();
      },
      [this, width, height, inverseViewProjection](const Data& d, graph::PassContext& pass) {
        const vk::Dispatch& vk = impl_->state->vk;
        const VkCommandBuffer commands = pass.commands();
        const VkViewport viewport{0, 0, float(width), float(height), 0, 1};
        const VkRect2D scissor{{0, 0}, {width, height}};
        vk.vkCmdSetViewport(commands, 0, 1, &viewport);
        vk.vkCmdSetScissor(commands, 0, 1, &scissor);
        vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipeline.get());
        vk::PushDescriptors()
            .sampledImage(0, pass.view(d.environment, {}, VK_IMAGE_VIEW_TYPE_CUBE), impl_->sampler.get())
            .push(*impl_->state, commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipelineLayout.get());
        vk.vkCmdPushConstants(commands, impl_->pipelineLayout.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                              sizeof(inverseViewProjection), &inverseViewProjection);
        vk.vkCmdDraw(commands, 3, 1, 0, 0);
      });
  PRISM_TRY(graph.compile(impl.resources));
  PRISM_TRY(graph::executeOneShot(*impl.state, graph, impl.resources, "bench.one_fetch"));
  if (auto timings = impl.resources.passTimings()) {
    for (const graph::PassTiming& timing : *timings) {
      if (timing.pass == "reference.one_fetch") return timing.milliseconds;
    }
  }
  return Error{"bench.one_fetch: no timestamp for the reference pass"};
}

}  // namespace prism::bench
