#include "passes/irradiance_cube.hpp"

#include "passes/linear_sampler.hpp"
#include "try.hpp"

namespace prism::passes {

Result<IrradianceCube> IrradianceCube::create(Context::State& state) {
  IrradianceCube pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.program_,
                   vk::ComputeProgram::create(state, "irradiance_cube.comp", bindings, 0, "irradiance_cube"));
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "irradiance_cube.sampler"));
  return pass;
}

uint32_t IrradianceCube::sourceMip(uint32_t sourceSize, uint32_t mipLevels) {
  uint32_t mip = 0;
  while (mip + 1 < mipLevels && (sourceSize >> mip) > kMaxSourceSize) ++mip;
  return mip;
}

graph::Texture IrradianceCube::add(graph::FrameGraph& graph, graph::Texture source,
                                   graph::Texture irradiance) const {
  struct Data {
    graph::Texture source, irradiance;
  };
  const graph::TextureDesc sourceDesc = graph.textureDesc(source);
  const uint32_t mip = sourceMip(sourceDesc.width, sourceDesc.mipLevels);
  const uint32_t size = graph.textureDesc(irradiance).width;
  return graph
      .addPass<Data>(
          "irradiance_cube", graph::Queue::Compute,
          [&](graph::Builder& b, Data& d) {
            d.source = b.read(source, graph::Access::SampledCompute, graph::Subresource::mip(mip));
            d.irradiance =
                b.write(irradiance, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
          },
          [this, mip, size](const Data& d, graph::PassContext& pass) {
            program_.bind(
                pass.commands(),
                vk::PushDescriptors()
                    .sampledImage(
                        0, pass.view(d.source, graph::Subresource::mip(mip), VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                        sampler_.get())
                    .storageImage(
                        1, pass.view(d.irradiance, graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_2D_ARRAY)));
            program_.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
          })
      .irradiance;
}

}  // namespace prism::passes
