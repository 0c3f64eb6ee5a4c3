// Proves the GPU fixture catches misuse: a copy that reads a storage image right after
// a compute shader wrote it, with no barrier between, must be reported by
// synchronization validation, naming the image by its debug name.
#include "gpu_fixture.hpp"
#include "passes/fill_pattern.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"

namespace prism {
namespace {

class ValidationFixture : public test::GpuTest {};

TEST_F(ValidationFixture, MissingBarrierIsReported) {
  constexpr uint32_t kSize = 8;
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R32G32B32A32_UINT;
  desc.extent = {kSize, kSize, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state(), desc, "test.hazard_image");
  ASSERT_TRUE(image.ok()) << image.error().message;
  auto view = vk::createImageView(state(), *image, "test.hazard_image.view");
  ASSERT_TRUE(view.ok());
  auto buffer = vk::createBuffer(
      state(), {kSize * kSize * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
      "test.hazard_readback");
  ASSERT_TRUE(buffer.ok());
  auto fill = passes::FillPattern::create(state());
  ASSERT_TRUE(fill.ok());

  const Status submitted = vk::submitOneShot(state(), "test.missing_barrier", [&](VkCommandBuffer cmd) {
    vk::imageBarrier(state(), cmd, image->get(), vk::wholeRange(*image), {},
                     {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    fill->record(cmd, view->get(), {kSize, kSize}, 1);
    // Deliberately no barrier: the copy reads what the dispatch is still writing.
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {kSize, kSize, 1};
    state().vk.vkCmdCopyImageToBuffer(cmd, image->get(), VK_IMAGE_LAYOUT_GENERAL, buffer->get(), 1, &region);
  });
  ASSERT_TRUE(submitted.ok()) << submitted.error().message;

  const ValidationReport report = takeValidationReport();
  ASSERT_GE(report.errors, 1u) << "synchronization validation missed the hazard";
  bool namesHazard = false;
  for (const std::string& message : report.messages) {
    if (message.find("SYNC-HAZARD-READ") != std::string::npos &&
        message.find("test.hazard_image") != std::string::npos) {
      namesHazard = true;
    }
  }
  EXPECT_TRUE(namesHazard) << test::describe(report);
}

}  // namespace
}  // namespace prism
