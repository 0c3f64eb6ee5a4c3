#include "passes/irradiance_cube.hpp"

#include <algorithm>

#include "passes/linear_sampler.hpp"
#include "try.hpp"

namespace prism::passes {

namespace {
constexpr VkDeviceSize kTileBytes = 2 * 16;  // (m, spread), (P, 0)
}

Result<IrradianceCube> IrradianceCube::create(Context::State& state) {
  IrradianceCube pass;
  const VkDescriptorType gatherBindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  const VkDescriptorType convolveBindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                               VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.gather_, vk::ComputeProgram::create(state, "irradiance_gather.comp", gatherBindings,
                                                            2 * sizeof(uint32_t), "irradiance_cube.gather"));
  PRISM_TRY_ASSIGN(pass.convolve_,
                   vk::ComputeProgram::create(state, "irradiance_cube.comp", convolveBindings, sizeof(uint32_t),
                                              "irradiance_cube.convolve"));
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "irradiance_cube.sampler"));
  return pass;
}

IrradianceCube::Tiling IrradianceCube::tiling(uint32_t sourceSize, uint32_t mipLevels) {
  Tiling t;
  while (t.mip + 1 < mipLevels && (sourceSize >> t.mip) > kMaxSourceSize) ++t.mip;
  const uint32_t size = std::max(1u, sourceSize >> t.mip);
  t.tileTexels = (size + kGrid - 1) / kGrid;
  t.grid = (size + t.tileTexels - 1) / t.tileTexels;
  return t;
}

graph::Texture IrradianceCube::add(graph::FrameGraph& graph, graph::Texture source,
                                   graph::Texture irradiance) const {
  const graph::TextureDesc sourceDesc = graph.textureDesc(source);
  const Tiling t = tiling(sourceDesc.width, sourceDesc.mipLevels);
  const uint32_t tileCount = 6 * t.grid * t.grid;
  struct Gather {
    graph::Texture source;
    graph::Buffer tiles;
  };
  const Gather& gathered = graph.addPass<Gather>(
      "irradiance_cube.gather", graph::Queue::Compute,
      [&](graph::Builder& b, Gather& d) {
        d.source = b.read(source, graph::Access::SampledCompute, graph::Subresource::mip(t.mip));
        d.tiles = b.write(b.create("irradiance_cube.tiles", graph::BufferDesc{tileCount * kTileBytes}),
                          graph::Access::StorageBufferWriteCompute);
      },
      [this, t](const Gather& d, graph::PassContext& pass) {
        const uint32_t push[] = {t.tileTexels, t.grid};
        gather_.bind(pass.commands(),
                     vk::PushDescriptors()
                         .sampledImage(0,
                                       pass.view(d.source, graph::Subresource::mip(t.mip),
                                                 VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                                       sampler_.get())
                         .storageBuffer(1, pass.buffer(d.tiles)),
                     push);
        gather_.dispatch(pass.commands(), vk::groupsFor(t.grid, 8), vk::groupsFor(t.grid, 8), 6);
      });
  struct Convolve {
    graph::Buffer tiles;
    graph::Texture irradiance;
  };
  const uint32_t size = graph.textureDesc(irradiance).width;
  return graph
      .addPass<Convolve>(
          "irradiance_cube.convolve", graph::Queue::Compute,
          [&](graph::Builder& b, Convolve& d) {
            d.tiles = b.read(gathered.tiles, graph::Access::StorageBufferReadCompute);
            d.irradiance =
                b.write(irradiance, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
          },
          [this, size, tileCount](const Convolve& d, graph::PassContext& pass) {
            convolve_.bind(
                pass.commands(),
                vk::PushDescriptors()
                    .storageBuffer(0, pass.buffer(d.tiles))
                    .storageImage(
                        1, pass.view(d.irradiance, graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_2D_ARRAY)),
                &tileCount);
            convolve_.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
          })
      .irradiance;
}

}  // namespace prism::passes
