#include "passes/brdf_lut.hpp"

#include "try.hpp"

namespace prism::passes {

Result<BrdfLut> BrdfLut::create(Context::State& state) {
  BrdfLut pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.program_, vk::ComputeProgram::create(state, "brdf_lut.comp", bindings,
                                                             sizeof(uint32_t), "brdf_lut"));
  return pass;
}

graph::Texture BrdfLut::add(graph::FrameGraph& graph, graph::Texture lut, uint32_t samples) const {
  struct Data {
    graph::Texture lut;
  };
  const graph::TextureDesc desc = graph.textureDesc(lut);
  return graph
      .addPass<Data>(
          "brdf_lut", graph::Queue::Compute,
          [&](graph::Builder& b, Data& d) {
            d.lut = b.write(lut, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
          },
          [this, desc, samples](const Data& d, graph::PassContext& pass) {
            program_.bind(pass.commands(),
                          vk::PushDescriptors().storageImage(0, pass.view(d.lut, graph::Subresource::mip(0))),
                          &samples);
            program_.dispatch(pass.commands(), vk::groupsFor(desc.width, 8), vk::groupsFor(desc.height, 8),
                              1);
          })
      .lut;
}

}  // namespace prism::passes
