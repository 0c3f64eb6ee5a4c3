#include "passes/irradiance_sh.hpp"

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"

namespace prism::passes {

Result<IrradianceSh> IrradianceSh::create(vk::ContextState& state) {
  IrradianceSh pass;
  const VkDescriptorType projectBindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                              VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  const VkDescriptorType reduceBindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(pass.project_, vk::ComputeProgram::create(state, "sh9_project.comp", projectBindings, 0,
                                                             "irradiance_sh.project"));
  PRISM_TRY_ASSIGN(pass.reduce_, vk::ComputeProgram::create(state, "sh9_reduce.comp", reduceBindings,
                                                            sizeof(uint32_t), "irradiance_sh.reduce"));
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "irradiance_sh.sampler"));
  return pass;
}

graph::Buffer IrradianceSh::add(graph::FrameGraph& graph, graph::Texture cube,
                                graph::Buffer coefficients) const {
  const uint32_t size = graph.textureDesc(cube).width;
  const uint32_t groups = vk::groupsFor(size, 32);  // 32x32 texels a group (sh9_project.comp)
  const uint32_t blocks = groups * groups * 6;
  struct Project {
    graph::Texture cube;
    graph::Buffer partials;
  };
  const Project& projected = graph.addPass<Project>(
      "irradiance_sh.project",
      [&](graph::Builder& b, Project& d) {
        d.cube = b.read(cube, graph::Access::SampledCompute, graph::Subresource::mip(0));
        d.partials =
            b.write(b.create("irradiance_sh.partials", graph::BufferDesc{VkDeviceSize(blocks) * 9 * 16}),
                    graph::Access::StorageBufferWriteCompute);
      },
      [this, groups](const Project& d, graph::PassContext& pass) {
        project_.bind(
            pass.commands(),
            vk::PushDescriptors()
                .sampledImage(0, pass.view(d.cube, graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                              sampler_.get())
                .storageBuffer(1, pass.buffer(d.partials)));
        project_.dispatch(pass.commands(), groups, groups, 6);
      });
  struct Reduce {
    graph::Buffer partials, coefficients;
  };
  return graph
      .addPass<Reduce>(
          "irradiance_sh.reduce",
          [&](graph::Builder& b, Reduce& d) {
            d.partials = b.read(projected.partials, graph::Access::StorageBufferReadCompute);
            d.coefficients = b.write(coefficients, graph::Access::StorageBufferWriteCompute);
          },
          [this, blocks](const Reduce& d, graph::PassContext& pass) {
            reduce_.bind(pass.commands(),
                         vk::PushDescriptors()
                             .storageBuffer(0, pass.buffer(d.partials))
                             .storageBuffer(1, pass.buffer(d.coefficients)),
                         &blocks);
            reduce_.dispatch(pass.commands(), 1, 1, 1);
          })
      .coefficients;
}

}  // namespace prism::passes
