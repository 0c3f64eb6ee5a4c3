#include "passes/default_textures.hpp"

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/commands.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

struct DefaultTextures::Impl {
  vk::ContextState* state = nullptr;
  std::string name;
  vk::Image white, normal, volume;
  vk::ImageView whiteView, normalView, volumeView;
  vk::Sampler sampler;
  bool cleared = false;  // set as the clearing pass records (frames are submitted in order)
};

Result<DefaultTextures> DefaultTextures::create(vk::ContextState& state, const std::string& name) {
  auto impl = std::make_shared<Impl>();
  impl->state = &state;
  impl->name = name;
  vk::ImageDesc desc;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  PRISM_TRY_ASSIGN(impl->white, vk::createImage(state, desc, name + ".default_white"));
  PRISM_TRY_ASSIGN(impl->normal, vk::createImage(state, desc, name + ".default_normal"));
  desc.type = VK_IMAGE_TYPE_3D;
  PRISM_TRY_ASSIGN(impl->volume, vk::createImage(state, desc, name + ".default_volume"));
  PRISM_TRY_ASSIGN(impl->whiteView, vk::createImageView(state, impl->white, name + ".default_white"));
  PRISM_TRY_ASSIGN(impl->normalView, vk::createImageView(state, impl->normal, name + ".default_normal"));
  PRISM_TRY_ASSIGN(impl->volumeView, vk::createImageView(state, impl->volume, name + ".default_volume"));
  PRISM_TRY_ASSIGN(impl->sampler, createLinearSampler(state, true, name + ".default_sampler"));
  DefaultTextures textures;
  textures.impl_ = std::move(impl);
  return textures;
}

MaterialTextures DefaultTextures::fill(const MaterialTextures& textures) const {
  MaterialTextures filled = textures;
  const VkImageView white = impl_->whiteView.get();
  const VkSampler sampler = impl_->sampler.get();
  const auto slot = [&](VkImageView& view, VkSampler& viewSampler, VkImageView fallback) {
    if (view != VK_NULL_HANDLE) return;
    view = fallback;
    viewSampler = sampler;
  };
  slot(filled.baseColor, filled.baseColorSampler, white);
  slot(filled.emissive, filled.emissiveSampler, white);
  slot(filled.metallicRoughness, filled.metallicRoughnessSampler, white);
  slot(filled.occlusion, filled.occlusionSampler, white);
  slot(filled.normal, filled.normalSampler, impl_->normalView.get());
  slot(filled.height, filled.heightSampler, white);
  slot(filled.specular, filled.specularSampler, white);
  slot(filled.lightMap, filled.lightMapSampler, white);
  slot(filled.volume, filled.volumeSampler, impl_->volumeView.get());
  slot(filled.specularColor, filled.specularColorSampler, white);
  slot(filled.transmission, filled.transmissionSampler, white);
  slot(filled.thickness, filled.thicknessSampler, white);
  return filled;
}

void DefaultTextures::addInitialization(graph::FrameGraph& graph) const {
  if (impl_->cleared) return;
  struct None {};
  graph.addPass<None>(
      impl_->name + ".defaults", [](graph::Builder& b, None&) { b.sideEffect(); },
      [impl = impl_](const None&, graph::PassContext& pass) {
        // Outside the graph's tracking: these images are Prism's own and only ever sampled
        // after this (every later frame's commands come after these in submission order).
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        const ResourceState undefined{};
        const ResourceState cleared{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                    VK_ACCESS_2_TRANSFER_WRITE_BIT};
        const ResourceState sampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
        const struct {
          const vk::Image& image;
          VkClearColorValue value;
        } clears[] = {{impl->white, {{1.0f, 1.0f, 1.0f, 1.0f}}},
                      {impl->normal, {{0.5f, 0.5f, 1.0f, 1.0f}}},
                      {impl->volume, {{1.0f, 1.0f, 1.0f, 1.0f}}}};
        for (const auto& [image, value] : clears) {
          vk::imageBarrier(*impl->state, pass.commands(), image.get(), range, undefined, cleared);
          impl->state->vk.vkCmdClearColorImage(pass.commands(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                               &value, 1, &range);
          vk::imageBarrier(*impl->state, pass.commands(), image.get(), range, cleared, sampled);
        }
        impl->cleared = true;
      });
}

}  // namespace prism::passes
