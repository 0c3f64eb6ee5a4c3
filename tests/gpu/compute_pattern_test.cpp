// A compute shader writes a known pattern into a storage image; the readback must
// match the CPU's pattern bit for bit.
#include <cstring>

#include "gpu_fixture.hpp"
#include "passes/fill_pattern.hpp"
#include "vk/commands.hpp"

namespace prism {
namespace {

class ComputePattern : public test::GpuTest {};

constexpr ResourceState kStorageWrite{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};

TEST_F(ComputePattern, StorageImageReadbackMatchesExactly) {
  constexpr uint32_t kWidth = 37, kHeight = 29, kSeed = 0xC0FFEEu;  // not multiples of 8
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R32G32B32A32_UINT;
  desc.extent = {kWidth, kHeight, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state(), desc, "test.pattern");
  ASSERT_TRUE(image.ok()) << image.error().message;
  auto view = vk::createImageView(state(), *image, "test.pattern.view");
  ASSERT_TRUE(view.ok()) << view.error().message;
  auto fill = passes::FillPattern::create(state());
  ASSERT_TRUE(fill.ok()) << fill.error().message;

  const Status submitted = vk::submitOneShot(state(), "test.fill_pattern", [&](VkCommandBuffer cmd) {
    vk::imageBarrier(state(), cmd, image->get(), vk::wholeRange(*image), {}, kStorageWrite);
    fill->record(cmd, view->get(), {kWidth, kHeight}, kSeed);
  });
  ASSERT_TRUE(submitted.ok()) << submitted.error().message;

  auto texels = vk::readImage(state(), *image, 0, 0, kStorageWrite);
  ASSERT_TRUE(texels.ok()) << texels.error().message;
  ASSERT_EQ(texels->size(), size_t(kWidth) * kHeight * 16);
  uint32_t mismatches = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      uint32_t got[4];
      std::memcpy(got, texels->data() + (size_t(y) * kWidth + x) * 16, 16);
      const auto want = passes::fillPatternTexel(x, y, kSeed);
      for (int c = 0; c < 4; ++c) {
        if (got[c] != want[c] && ++mismatches <= 5) {
          ADD_FAILURE() << "texel (" << x << ", " << y << ") component " << c << ": " << got[c]
                        << " != " << want[c];
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

}  // namespace
}  // namespace prism
