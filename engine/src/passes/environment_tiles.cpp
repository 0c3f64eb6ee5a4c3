#include "passes/environment_tiles.hpp"

#include <algorithm>

#include "passes/linear_sampler.hpp"
#include "try.hpp"

namespace prism::passes {

Result<EnvironmentTiles> EnvironmentTiles::create(Context::State& state) {
  EnvironmentTiles pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(pass.program_, vk::ComputeProgram::create(state, "environment_tiles.comp", bindings,
                                                             2 * sizeof(uint32_t), "environment_tiles"));
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "environment_tiles.sampler"));
  return pass;
}

EnvironmentTiles::Tiling EnvironmentTiles::tiling(uint32_t sourceSize, uint32_t mipLevels, uint32_t maxGrid) {
  Tiling t;
  while (t.mip + 1 < mipLevels && (sourceSize >> t.mip) > kMaxSourceSize) ++t.mip;
  const uint32_t size = std::max(1u, sourceSize >> t.mip);
  t.tileTexels = (size + maxGrid - 1) / maxGrid;
  t.grid = (size + t.tileTexels - 1) / t.tileTexels;
  return t;
}

EnvironmentTiles::Tiles EnvironmentTiles::add(graph::FrameGraph& graph, graph::Texture source,
                                              const std::string& name, uint32_t maxGrid) const {
  const graph::TextureDesc sourceDesc = graph.textureDesc(source);
  const Tiling t = tiling(sourceDesc.width, sourceDesc.mipLevels, maxGrid);
  struct Data {
    graph::Texture source;
    graph::Buffer tiles;
  };
  const graph::Buffer tiles =
      graph
          .addPass<Data>(
              name + ".tiles", graph::Queue::Compute,
              [&](graph::Builder& b, Data& d) {
                d.source = b.read(source, graph::Access::SampledCompute, graph::Subresource::mip(t.mip));
                d.tiles = b.write(b.create(name + ".tiles", graph::BufferDesc{t.tileCount() * kTileBytes}),
                                  graph::Access::StorageBufferWriteCompute);
              },
              [this, t](const Data& d, graph::PassContext& pass) {
                const uint32_t push[] = {t.tileTexels, t.grid};
                program_.bind(pass.commands(),
                              vk::PushDescriptors()
                                  .sampledImage(0,
                                                pass.view(d.source, graph::Subresource::mip(t.mip),
                                                          VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                                                sampler_.get())
                                  .storageBuffer(1, pass.buffer(d.tiles)),
                              push);
                program_.dispatch(pass.commands(), vk::groupsFor(t.grid, 8), vk::groupsFor(t.grid, 8), 6);
              })
          .tiles;
  return {tiles, t.tileCount()};
}

}  // namespace prism::passes
