#include "passes/environment_tiles.hpp"

#include <cmath>

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"

namespace prism::passes {
namespace {
struct Push {
  uint32_t size;
  uint32_t level;
  uint32_t levels;
};
}  // namespace

uint32_t EnvironmentTiles::Tree::grid(uint32_t level) const {
  const uint32_t side = 1u << level;  // texels per tile side: kBranch^level
  return (size + side - 1) / side;
}

uint32_t EnvironmentTiles::Tree::levelWithRadius(float radians) const {
  uint32_t level = 1;
  // Half the diagonal of a 2^level-texel square at a face's centre.
  while (level < levels && std::atan(std::sqrt(2.0f) * float(1u << (level + 1)) / float(size)) <= radians)
    ++level;
  return level;
}

uint32_t EnvironmentTiles::Tree::tileCount() const {
  uint32_t count = 0;
  for (uint32_t level = 1; level <= levels; ++level) count += 6 * grid(level) * grid(level);
  return count;
}

EnvironmentTiles::Tree EnvironmentTiles::tree(uint32_t sourceSize, uint32_t mipLevels) {
  Tree t;
  while (t.mip + 1 < mipLevels && (sourceSize >> t.mip) > kMaxLeafSize) ++t.mip;
  t.size = std::max(1u, sourceSize >> t.mip);
  while (t.levels < kMaxLevels && t.grid(t.levels) > kMaxRootGrid) ++t.levels;
  return t;
}

Result<EnvironmentTiles> EnvironmentTiles::create(vk::ContextState& state) {
  EnvironmentTiles pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(pass.program_, vk::ComputeProgram::create(state, "environment_tiles.comp", bindings,
                                                             sizeof(Push), "environment_tiles"));
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "environment_tiles.sampler"));
  return pass;
}

EnvironmentTiles::Tiles EnvironmentTiles::add(graph::FrameGraph& graph, graph::Texture source,
                                              const std::string& name) const {
  const graph::TextureDesc desc = graph.textureDesc(source);
  const Tree t = tree(desc.width, desc.mipLevels);
  struct Data {
    graph::Texture source;
    graph::Buffer tiles;
  };
  graph::Buffer tiles;
  // One pass a level: level k reads level k - 1 (level 1 reads the texels).
  for (uint32_t level = 1; level <= t.levels; ++level) {
    tiles =
        graph
            .addPass<Data>(
                name + ".tiles." + std::to_string(level),
                [&](graph::Builder& b, Data& d) {
                  d.source = b.read(source, graph::Access::SampledCompute, graph::Subresource::mip(t.mip));
                  d.tiles =
                      level == 1
                          ? b.write(b.create(name + ".tiles", graph::BufferDesc{t.tileCount() * kTileBytes}),
                                    graph::Access::StorageBufferWriteCompute)
                          : b.write(tiles, graph::Access::StorageBufferReadWriteCompute);
                },
                [this, t, level](const Data& d, graph::PassContext& pass) {
                  const Push push{t.size, level, t.levels};
                  program_.bind(pass.commands(),
                                vk::PushDescriptors()
                                    .sampledImage(0,
                                                  pass.view(d.source, graph::Subresource::mip(t.mip),
                                                            VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                                                  sampler_.get())
                                    .storageBuffer(1, pass.buffer(d.tiles)),
                                &push);
                  const uint32_t grid = t.grid(level);
                  program_.dispatch(pass.commands(), vk::groupsFor(grid, 8), vk::groupsFor(grid, 8), 6);
                })
            .tiles;
  }
  return {tiles, t};
}

}  // namespace prism::passes
