#include "passes/brdf_lut.hpp"

#include "prism/try.hpp"

namespace prism::passes {

Result<BrdfLut> BrdfLut::create(vk::ContextState& state) {
  BrdfLut pass;
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  PRISM_TRY_ASSIGN(pass.program_, vk::ComputeProgram::create(state, "brdf_lut.comp", bindings,
                                                             sizeof(uint32_t), "brdf_lut"));
  return pass;
}

BrdfLut::Textures BrdfLut::add(graph::FrameGraph& graph, graph::Texture lut, graph::Texture averageAlbedo,
                               uint32_t samples) const {
  const graph::TextureDesc desc = graph.textureDesc(lut);
  return graph.addPass<Textures>(
      "brdf_lut",
      [&](graph::Builder& b, Textures& d) {
        if (samples == 0) b.fail("samples must be at least 1");
        d.lut = b.write(lut, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
        d.averageAlbedo =
            b.write(averageAlbedo, graph::Access::StorageWriteCompute, graph::Subresource::mip(0));
      },
      [this, desc, samples](const Textures& d, graph::PassContext& pass) {
        program_.bind(pass.commands(),
                      vk::PushDescriptors()
                          .storageImage(0, pass.view(d.lut, graph::Subresource::mip(0)))
                          .storageImage(1, pass.view(d.averageAlbedo, graph::Subresource::mip(0))),
                      &samples);
        program_.dispatch(pass.commands(), 1, desc.height, 1);  // a work group a row
      });
}

}  // namespace prism::passes
