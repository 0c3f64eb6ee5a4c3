#include "prism/passes/mipgen.hpp"

#include <algorithm>
#include <string>

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

struct MipChain::Impl {
  vk::ComputeProgram program;
  vk::Sampler sampler;
};

Result<MipChain> MipChain::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  MipChain pass;
  pass.impl_ = std::make_shared<Impl>();
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.impl_->program, vk::ComputeProgram::create(state, "downsample.comp", bindings,
                                                                   sizeof(uint32_t), "mipgen"));
  PRISM_TRY_ASSIGN(pass.impl_->sampler, createLinearSampler(state, false, "mipgen.sampler"));
  return pass;
}

graph::Texture MipChain::add(graph::FrameGraph& graph, graph::Texture texture) const {
  struct Data {
    graph::Texture texture;
  };
  const graph::TextureDesc desc = graph.textureDesc(texture);
  // Named after the texture: a frame may build several chains, and timings go by name.
  const std::string prefix = "mipgen." + std::string(graph.resourceName(graph.resourceOf(texture))) + ".";
  for (uint32_t mip = 1; mip < desc.mipLevels; ++mip) {
    const uint32_t width = std::max(1u, desc.width >> mip), height = std::max(1u, desc.height >> mip);
    texture =
        graph
            .addPass<Data>(
                prefix + std::to_string(mip),
                [&](graph::Builder& b, Data& d) {
                  d.texture =
                      b.read(texture, graph::Access::SampledCompute, graph::Subresource::mip(mip - 1));
                  d.texture =
                      b.write(d.texture, graph::Access::StorageWriteCompute, graph::Subresource::mip(mip));
                },
                [this, mip, width, height, layers = desc.layers,
                 cube = uint32_t(desc.type == graph::TextureType::Cube)](const Data& d,
                                                                         graph::PassContext& pass) {
                  impl_->program.bind(pass.commands(),
                                      vk::PushDescriptors()
                                          .sampledImage(0,
                                                        pass.view(d.texture, graph::Subresource::mip(mip - 1),
                                                                  VK_IMAGE_VIEW_TYPE_2D_ARRAY),
                                                        impl_->sampler.get())
                                          .storageImage(1, pass.view(d.texture, graph::Subresource::mip(mip),
                                                                     VK_IMAGE_VIEW_TYPE_2D_ARRAY)),
                                      &cube);
                  impl_->program.dispatch(pass.commands(), vk::groupsFor(width, 8), vk::groupsFor(height, 8),
                                          layers);
                })
            .texture;
  }
  return texture;
}

}  // namespace prism::passes
