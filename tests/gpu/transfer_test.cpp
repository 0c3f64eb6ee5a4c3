// Staged upload and readback round-trip texels exactly, per mip and layer.
#include <cstring>
#include <vector>

#include "gpu_fixture.hpp"
#include "vk/commands.hpp"

namespace prism {
namespace {

class Transfer : public test::GpuTest {};

constexpr ResourceState kSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

std::vector<std::byte> texelsFor(uint32_t count, float base) {
  std::vector<float> values(count * 4);
  for (uint32_t i = 0; i < values.size(); ++i) values[i] = base + float(i) * 0.25f;
  std::vector<std::byte> bytes(values.size() * sizeof(float));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

TEST_F(Transfer, UploadThenReadBackEveryMipAndLayer) {
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  desc.extent = {8, 4, 1};
  desc.mipLevels = 3;
  desc.arrayLayers = 2;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state(), desc, "test.transfer");
  ASSERT_TRUE(image.ok()) << image.error().message;
  for (uint32_t layer = 0; layer < 2; ++layer) {
    for (uint32_t mip = 0; mip < 3; ++mip) {
      const uint32_t texels = (8u >> mip) * std::max(1u, 4u >> mip);
      const auto bytes = texelsFor(texels, float(layer * 100 + mip * 10));
      const Status uploaded = vk::uploadImage(state(), *image, mip, layer, bytes, kSampled);
      ASSERT_TRUE(uploaded.ok()) << uploaded.error().message;
      auto read = vk::readImage(state(), *image, mip, layer, kSampled);
      ASSERT_TRUE(read.ok()) << read.error().message;
      EXPECT_EQ(*read, bytes) << "mip " << mip << " layer " << layer;
    }
  }
}

TEST_F(Transfer, WrongSizesAndRangesAreErrors) {
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R8G8B8A8_UNORM;
  desc.extent = {4, 4, 1};
  desc.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state(), desc, "test.transfer_small");
  ASSERT_TRUE(image.ok());
  const std::vector<std::byte> tooFew(10);
  const Status wrongSize = vk::uploadImage(state(), *image, 0, 0, tooFew, kSampled);
  ASSERT_FALSE(wrongSize.ok());
  EXPECT_NE(wrongSize.error().message.find("needs 64"), std::string::npos) << wrongSize.error().message;
  const auto outside = vk::readImage(state(), *image, 1, 0, kSampled);
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("mip 1"), std::string::npos) << outside.error().message;
}

}  // namespace
}  // namespace prism
