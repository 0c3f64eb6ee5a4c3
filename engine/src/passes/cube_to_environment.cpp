#include "prism/passes/cube_to_environment.hpp"

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

struct CubeToEnvironment::Impl {
  vk::ComputeProgram program;
  vk::Sampler sampler;
};

Result<CubeToEnvironment> CubeToEnvironment::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  CubeToEnvironment pass;
  pass.impl_ = std::make_shared<Impl>();
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.impl_->program,
                   vk::ComputeProgram::create(state, "cube_to_environment.comp", bindings, sizeof(uint32_t),
                                              "cube_to_environment"));
  PRISM_TRY_ASSIGN(pass.impl_->sampler, createLinearSampler(state, false, "cube_to_environment.sampler"));
  return pass;
}

graph::Texture CubeToEnvironment::add(graph::FrameGraph& graph, graph::Texture cube, EnvironmentLayout layout,
                                      graph::Texture target) const {
  struct Data {
    graph::Texture cube, target;
  };
  const graph::TextureDesc desc = graph.textureDesc(target);
  return graph
      .addPass<Data>(
          "cube_to_environment",
          [&](graph::Builder& b, Data& d) {
            if (const std::string problem = layoutProblem(layout, desc.width, desc.height); !problem.empty())
              b.fail(problem);
            d.cube = b.read(cube, graph::Access::SampledCompute);
            d.target = b.write(target, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
          },
          [this, layout, desc](const Data& d, graph::PassContext& pass) {
            const uint32_t mapping = uint32_t(layout);
            impl_->program.bind(
                pass.commands(),
                vk::PushDescriptors()
                    .sampledImage(0, pass.view(d.cube, {}, VK_IMAGE_VIEW_TYPE_CUBE), impl_->sampler.get())
                    .storageImage(1, pass.view(d.target, graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_2D)),
                &mapping);
            impl_->program.dispatch(pass.commands(), vk::groupsFor(desc.width, 8),
                                    vk::groupsFor(desc.height, 8), 1);
          })
      .target;
}

}  // namespace prism::passes
