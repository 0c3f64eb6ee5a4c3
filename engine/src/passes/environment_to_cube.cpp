#include "prism/passes/environment_to_cube.hpp"

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

std::string layoutProblem(EnvironmentLayout layout, uint32_t width, uint32_t height) {
  if (layout != EnvironmentLayout::SphereMap || width == height) return {};
  return "a sphere map must be square, this one is " + std::to_string(width) + "x" + std::to_string(height);
}

struct EnvironmentToCube::Impl {
  vk::ComputeProgram program;
  vk::Sampler repeatU;
  vk::Sampler clamped;
};

Result<EnvironmentToCube> EnvironmentToCube::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  EnvironmentToCube pass;
  pass.impl_ = std::make_shared<Impl>();
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.impl_->program,
                   vk::ComputeProgram::create(state, "environment_to_cube.comp", bindings,
                                              2 * sizeof(uint32_t), "environment_to_cube"));
  PRISM_TRY_ASSIGN(pass.impl_->repeatU,
                   createLinearSampler(state, true, "environment_to_cube.equirect_sampler"));
  PRISM_TRY_ASSIGN(pass.impl_->clamped,
                   createLinearSampler(state, false, "environment_to_cube.sphere_sampler"));
  return pass;
}

graph::Texture EnvironmentToCube::add(graph::FrameGraph& graph, graph::Texture source,
                                      EnvironmentLayout layout, graph::Texture cube) const {
  struct Data {
    graph::Texture source, cube;
  };
  const uint32_t size = graph.textureDesc(cube).width;
  const graph::TextureDesc sourceDesc = graph.textureDesc(source);
  const VkSampler sampler =
      layout == EnvironmentLayout::Equirect ? impl_->repeatU.get() : impl_->clamped.get();
  return graph
      .addPass<Data>(
          "environment_to_cube",
          [&](graph::Builder& b, Data& d) {
            if (const std::string problem = layoutProblem(layout, sourceDesc.width, sourceDesc.height);
                !problem.empty())
              b.fail(problem);
            d.source = b.read(source, graph::Access::SampledCompute);
            d.cube = b.write(cube, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
          },
          [this, layout, size, sampler](const Data& d, graph::PassContext& pass) {
            const uint32_t push[2] = {uint32_t(layout), size};
            impl_->program.bind(pass.commands(),
                                vk::PushDescriptors()
                                    .sampledImage(0, pass.view(d.source, {}, VK_IMAGE_VIEW_TYPE_2D), sampler)
                                    .storageImage(1, pass.view(d.cube, graph::Subresource::mip(0),
                                                               VK_IMAGE_VIEW_TYPE_2D_ARRAY)),
                                push);
            impl_->program.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
          })
      .cube;
}

}  // namespace prism::passes
