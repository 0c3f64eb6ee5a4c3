#include "passes/irradiance_cube.hpp"

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"

namespace prism::passes {
namespace {
struct Push {
  float horizonRadius;
  uint32_t sourceSize;
  uint32_t levels;
};
}  // namespace

Result<IrradianceCube> IrradianceCube::create(vk::ContextState& state) {
  IrradianceCube pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                       VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(pass.convolve_, vk::ComputeProgram::create(state, "irradiance_cube.comp", bindings,
                                                              sizeof(Push), "irradiance_cube.convolve"));
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "irradiance_cube.sampler"));
  return pass;
}

graph::Texture IrradianceCube::add(graph::FrameGraph& graph, graph::Texture source,
                                   const EnvironmentTiles::Tiles& tiles, graph::Texture irradiance,
                                   RadianceStore& store, uint32_t baseLayer) const {
  const graph::Subresource faces{0, 1, baseLayer, 6};
  const Push push{kHorizonRadius, tiles.tree.size, tiles.tree.levels};
  struct Convolve {
    graph::Buffer tiles;
    graph::Texture source, irradiance;
    graph::Buffer store;
  };
  const uint32_t size = graph.textureDesc(irradiance).width;
  const Convolve& convolved = graph.addPass<Convolve>(
      "irradiance_cube.convolve",
      [&](graph::Builder& b, Convolve& d) {
        d.tiles = b.read(tiles.buffer, graph::Access::StorageBufferReadCompute);
        d.source = b.read(source, graph::Access::SampledCompute, graph::Subresource::mip(tiles.tree.mip));
        d.irradiance = b.write(irradiance, graph::Access::StorageWriteCompute, faces);
        d.store = b.write(store.buffer, graph::Access::StorageBufferReadWriteCompute);
      },
      [this, size, push, faces, mip = tiles.tree.mip](const Convolve& d, graph::PassContext& pass) {
        convolve_.bind(
            pass.commands(),
            vk::PushDescriptors()
                .storageBuffer(0, pass.buffer(d.tiles))
                .sampledImage(1,
                              pass.view(d.source, graph::Subresource::mip(mip), VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                              sampler_.get())
                .storageImage(2, pass.view(d.irradiance, faces, VK_IMAGE_VIEW_TYPE_2D_ARRAY))
                .storageBuffer(3, pass.buffer(d.store)),
            &push);
        convolve_.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
      });
  store.buffer = convolved.store;
  return convolved.irradiance;
}

}  // namespace prism::passes
