#include "pattern_frame.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "graph/execute_one_shot.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::test {

Result<PatternFrame> PatternFrame::create(Context& context) {
  PRISM_TRY_ASSIGN(passes::FillPattern fill, passes::FillPattern::create(vk::stateOf(context)));
  return PatternFrame(std::move(fill));
}

Status PatternFrame::run(Context& context, graph::GraphResources& resources, uint32_t size, uint32_t seed,
                         const Executor& execute) const {
  using namespace graph;
  vk::ContextState& state = vk::stateOf(context);
  const uint32_t corner = std::min(size, 64u);
  const VkDeviceSize bytes = VkDeviceSize(corner) * corner * 16;
  PRISM_TRY_ASSIGN(
      const vk::Buffer readback,
      vk::createBuffer(state, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
                       "test.pattern_readback"));
  FrameGraph graph;
  struct Filled {
    Texture pattern;
  };
  const Filled& filled = graph.addPass<Filled>(
      "fill",
      [&](Builder& b, Filled& d) {
        d.pattern = b.create("pattern", TextureDesc::image2D(VK_FORMAT_R32G32B32A32_UINT, size, size));
        d.pattern = b.write(d.pattern, Access::StorageWriteCompute);
      },
      [this, size, seed](const Filled& d, PassContext& pass) {
        fill_.record(pass.commands(), pass.view(d.pattern), {size, size}, seed);
      });
  struct Copied {
    Texture pattern;
    Buffer target;
  };
  graph.addPass<Copied>(
      "copy",
      [&](Builder& b, Copied& d) {
        d.pattern = b.read(filled.pattern, Access::TransferSrc);
        ImportedBuffer host;
        host.buffer = readback.get();
        host.desc = {bytes};
        host.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        host.hasExit = true;
        host.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        d.target = b.write(b.importBuffer("readback", host), Access::TransferDst);
      },
      [&state, corner](const Copied& d, PassContext& pass) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {corner, corner, 1};
        state.vk.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.pattern),
                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pass.buffer(d.target), 1,
                                        &region);
      });
  PRISM_TRY(graph.compile(resources));
  PRISM_TRY(execute ? execute(graph, resources)
                    : executeOneShot(state, graph, resources, "test.pattern_frame"));
  const auto* words = reinterpret_cast<const uint32_t*>(readback.mapped());
  for (uint32_t y = 0; y < corner; ++y) {
    for (uint32_t x = 0; x < corner; ++x) {
      const auto want = passes::fillPatternTexel(x, y, seed);
      if (std::memcmp(&words[(size_t(y) * corner + x) * 4], want.data(), 16) != 0)
        return Error{"pattern frame: texel (" + std::to_string(x) + ", " + std::to_string(y) + ") is wrong"};
    }
  }
  return {};
}

}  // namespace prism::test
