#include "passes/irradiance_cube.hpp"

#include "try.hpp"

namespace prism::passes {

Result<IrradianceCube> IrradianceCube::create(Context::State& state) {
  IrradianceCube pass;
  PRISM_TRY_ASSIGN(pass.tiles_, EnvironmentTiles::create(state));
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.convolve_, vk::ComputeProgram::create(state, "irradiance_cube.comp", bindings,
                                                              sizeof(uint32_t), "irradiance_cube.convolve"));
  return pass;
}

graph::Texture IrradianceCube::add(graph::FrameGraph& graph, graph::Texture source,
                                   graph::Texture irradiance) const {
  const EnvironmentTiles::Tiles tiles = tiles_.add(graph, source, "irradiance_cube", kTileGrid);
  const uint32_t tileCount = tiles.count;
  struct Convolve {
    graph::Buffer tiles;
    graph::Texture irradiance;
  };
  const uint32_t size = graph.textureDesc(irradiance).width;
  return graph
      .addPass<Convolve>(
          "irradiance_cube.convolve", graph::Queue::Compute,
          [&](graph::Builder& b, Convolve& d) {
            d.tiles = b.read(tiles.buffer, graph::Access::StorageBufferReadCompute);
            d.irradiance =
                b.write(irradiance, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
          },
          [this, size, tileCount](const Convolve& d, graph::PassContext& pass) {
            convolve_.bind(pass.commands(),
                           vk::PushDescriptors()
                               .storageBuffer(0, pass.buffer(d.tiles))
                               .storageImage(1, pass.view(d.irradiance, graph::Subresource::mip(0),
                                                          VK_IMAGE_VIEW_TYPE_2D_ARRAY)),
                           &tileCount);
            convolve_.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
          })
      .irradiance;
}

}  // namespace prism::passes
