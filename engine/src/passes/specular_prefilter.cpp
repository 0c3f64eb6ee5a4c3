#include "passes/specular_prefilter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "math/ggx.hpp"
#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"

namespace prism::passes {
namespace {
struct Push {
  float roughness;
  uint32_t samples;
  uint32_t filtered;
  float lodBias;
};
// specular_tiles.comp reads the first three; specular_lobe.comp all, `level` being the roots'.
struct TreePush {
  float roughness;
  uint32_t sourceSize;
  uint32_t level;
  float lobeOpening;
  float peakOpening;
};
}  // namespace

Result<SpecularPrefilter> SpecularPrefilter::create(vk::ContextState& state) {
  SpecularPrefilter pass;
  pass.state_ = &state;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(pass.program_, vk::ComputeProgram::create(state, "specular_prefilter.comp", bindings,
                                                             sizeof(Push), "specular_prefilter"));
  const VkDescriptorType tileBindings[] = {
      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
      VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(pass.tileProgram_, vk::ComputeProgram::create(state, "specular_tiles.comp", tileBindings,
                                                                 sizeof(TreePush), "specular_tiles"));
  PRISM_TRY_ASSIGN(pass.lobeProgram_, vk::ComputeProgram::create(state, "specular_lobe.comp", tileBindings,
                                                                 sizeof(TreePush), "specular_lobe"));
  PRISM_TRY_ASSIGN(pass.storeProgram_, vk::ComputeProgram::create(state, "cube_store.comp", bindings, 0,
                                                                  "specular.level0_store"));
  // FIS reads the nearest mip (bilinear): trilinear doubles the taps for a little less
  // error (the benchmark's level 1 with a bright sun: 1.06% instead of 1.31%, 28% slower).
  PRISM_TRY_ASSIGN(pass.sampler_, createLinearSampler(state, false, "specular_prefilter.sampler",
                                                      VK_SAMPLER_MIPMAP_MODE_NEAREST));
  return pass;
}

uint32_t SpecularSettings::samplesFor(uint32_t mip) const {
  if (mip == 0) return samples;
  if (samplesPerLevel.empty()) return samples << std::min(mip - 1, 2u);
  return samplesPerLevel[std::min<size_t>(mip - 1, samplesPerLevel.size() - 1)];
}

std::string SpecularSettings::problem() const {
  const auto badCount = [](uint32_t count) { return count == 0 || count > kMaxSamples; };
  if (badCount(samples) || std::any_of(samplesPerLevel.begin(), samplesPerLevel.end(), badCount))
    return "sample counts must be from 1 to " + std::to_string(kMaxSamples);
  if (!std::isfinite(lodBias)) return "lodBias is not finite";
  if (std::isnan(tileRoughness)) return "tileRoughness is NaN";
  if (!(tileRadius > 0.0f) || !std::isfinite(tileRadius)) return "tileRadius must be finite and above 0";
  if (!(lobeOpening >= 0.0f && lobeOpening <= kMaxOpening) ||
      !(peakOpening > 0.0f && peakOpening <= kMaxOpening))
    return "lobeOpening must be from 0 to 4 and peakOpening above 0 and at most 4";
  return {};
}

bool SpecularPrefilter::readsTiles(uint32_t mip, uint32_t levels, const SpecularSettings& settings) {
  if (mip == 0 || !settings.filtered) return false;
  return math::roughnessForMip(mip, levels) >= settings.tileRoughness || settings.lobeOpening > 0.0f;
}

graph::Texture SpecularPrefilter::add(graph::FrameGraph& graph, graph::Texture environment,
                                      const EnvironmentTiles::Tiles& tiles, graph::Texture chain,
                                      RadianceStore& store, const SpecularSettings& settings) const {
  const uint32_t levels = graph.textureDesc(chain).mipLevels;
  for (uint32_t mip = 0; mip < levels; ++mip)
    chain = addLevel(graph, environment, &tiles, chain, store, mip, settings);
  return chain;
}

graph::Texture SpecularPrefilter::addLevel(graph::FrameGraph& graph, graph::Texture environment,
                                           const EnvironmentTiles::Tiles* tiles, graph::Texture chain,
                                           RadianceStore& store, uint32_t mip,
                                           const SpecularSettings& settings, uint32_t baseLayer) const {
  const graph::TextureDesc desc = graph.textureDesc(chain);
  const graph::Subresource faces{mip, 1, baseLayer, 6};
  const std::string name = "specular.level" + std::to_string(mip);
  if (mip == 0 && (desc.format != graph.textureDesc(environment).format || store.storage.scale != 1.0f)) {
    // Level 0 of another format or scale: the unfiltered environment through the store.
    struct Store {
      graph::Texture environment, chain;
      graph::Buffer store;
    };
    const Store& stored = graph.addPass<Store>(
        name,
        [&](graph::Builder& b, Store& d) {
          if (const std::string problem = settings.problem(); !problem.empty()) b.fail(problem);
          d.environment = b.read(environment, graph::Access::SampledCompute, graph::Subresource::mip(0));
          d.chain = b.write(chain, graph::Access::StorageWriteCompute, faces);
          d.store = b.write(store.buffer, graph::Access::StorageBufferReadWriteCompute);
        },
        [this, faces, size = desc.width](const Store& d, graph::PassContext& pass) {
          storeProgram_.bind(
              pass.commands(),
              vk::PushDescriptors()
                  .sampledImage(
                      0, pass.view(d.environment, graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                      sampler_.get())
                  .storageImage(1, pass.view(d.chain, faces, VK_IMAGE_VIEW_TYPE_2D_ARRAY))
                  .storageBuffer(2, pass.buffer(d.store)));
          storeProgram_.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
        });
    store.buffer = stored.store;
    return stored.chain;
  }
  if (mip == 0) {
    // Level 0 of the environment's own format at scale 1: the unfiltered environment, copied.
    struct Copy {
      graph::Texture environment, chain;
    };
    return graph
        .addPass<Copy>(
            name,
            [&](graph::Builder& b, Copy& d) {
              if (const std::string problem = settings.problem(); !problem.empty()) b.fail(problem);
              d.environment = b.read(environment, graph::Access::TransferSrc, graph::Subresource::mip(0));
              d.chain = b.write(chain, graph::Access::TransferDst, faces);
            },
            [this, desc, baseLayer](const Copy& d, graph::PassContext& pass) {
              VkImageCopy region{};
              region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 6};
              region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, baseLayer, 6};
              region.extent = {desc.width, desc.height, 1};
              state_->vk.vkCmdCopyImage(pass.commands(), pass.image(d.environment),
                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pass.image(d.chain),
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            })
        .chain;
  }
  const uint32_t size = std::max(1u, desc.width >> mip);
  const float roughness = math::roughnessForMip(mip, desc.mipLevels);
  if (readsTiles(mip, desc.mipLevels, settings)) {
    struct TileLevel {
      graph::Buffer tiles;
      graph::Texture environment, chain;
      graph::Buffer store;
    };
    const bool rough = roughness >= settings.tileRoughness;
    const TreePush push = rough ? TreePush{roughness, tiles->tree.size,
                                           tiles->tree.levelWithRadius(std::min(
                                               settings.tileRadius * roughness * roughness, kMaxTileRadius))}
                                : TreePush{roughness, tiles->tree.size, tiles->tree.levels, settings.lobeOpening,
                                           settings.peakOpening};
    const vk::ComputeProgram* program = rough ? &tileProgram_ : &lobeProgram_;
    const uint32_t treeMip = tiles->tree.mip;
    const TileLevel& level = graph.addPass<TileLevel>(
        name,
        [&](graph::Builder& b, TileLevel& d) {
          d.tiles = b.read(tiles->buffer, graph::Access::StorageBufferReadCompute);
          d.environment =
              b.read(environment, graph::Access::SampledCompute, graph::Subresource::mip(treeMip));
          d.chain = b.write(chain, graph::Access::StorageWriteCompute, faces);
          d.store = b.write(store.buffer, graph::Access::StorageBufferReadWriteCompute);
        },
        [this, program, faces, size, push, treeMip](const TileLevel& d, graph::PassContext& pass) {
          program->bind(pass.commands(),
                        vk::PushDescriptors()
                            .storageBuffer(0, pass.buffer(d.tiles))
                            .sampledImage(1,
                                          pass.view(d.environment, graph::Subresource::mip(treeMip),
                                                    VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                                          sampler_.get())
                            .storageImage(2, pass.view(d.chain, faces, VK_IMAGE_VIEW_TYPE_2D_ARRAY))
                            .storageBuffer(3, pass.buffer(d.store)),
                        &push);
          program->dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
        });
    store.buffer = level.store;
    return level.chain;
  }
  struct Level {
    graph::Texture environment, chain;
    graph::Buffer store;
  };
  const Push push{roughness, settings.samplesFor(mip), settings.filtered ? 1u : 0u, settings.lodBias};
  const Level& level = graph.addPass<Level>(
      name,
      [&](graph::Builder& b, Level& d) {
        d.environment = b.read(environment, graph::Access::SampledCompute);
        d.chain = b.write(chain, graph::Access::StorageWriteCompute, faces);
        d.store = b.write(store.buffer, graph::Access::StorageBufferReadWriteCompute);
      },
      [this, faces, size, push](const Level& d, graph::PassContext& pass) {
        program_.bind(
            pass.commands(),
            vk::PushDescriptors()
                .sampledImage(0, pass.view(d.environment, {}, VK_IMAGE_VIEW_TYPE_CUBE), sampler_.get())
                .storageImage(1, pass.view(d.chain, faces, VK_IMAGE_VIEW_TYPE_2D_ARRAY))
                .storageBuffer(2, pass.buffer(d.store)),
            &push);
        program_.dispatch(pass.commands(), vk::groupsFor(size, 8), vk::groupsFor(size, 8), 6);
      });
  store.buffer = level.store;
  return level.chain;
}

}  // namespace prism::passes
