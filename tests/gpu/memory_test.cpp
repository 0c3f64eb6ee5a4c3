// Device memory: sub-allocation from shared blocks, dedicated blocks for large
// resources, and bytes in use tracked exactly.
#include <vector>

#include "gpu_fixture.hpp"
#include "vk/resources.hpp"

namespace prism {
namespace {

class DeviceMemoryTest : public test::GpuTest {};

TEST_F(DeviceMemoryTest, SmallBuffersShareOneBlock) {
  const uint64_t before = context().deviceBytesInUse();
  const size_t blocksBefore = state().memory->blockCount();
  std::vector<vk::Buffer> buffers;
  for (int i = 0; i < 200; ++i) {
    auto buffer = vk::createBuffer(
        state(), {1000 + VkDeviceSize(i), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::DeviceLocal},
        "test.small_buffer");
    ASSERT_TRUE(buffer.ok()) << buffer.error().message;
    buffers.push_back(std::move(buffer).value());
  }
  EXPECT_GE(context().deviceBytesInUse() - before, 200u * 1000u);
  EXPECT_LE(state().memory->blockCount() - blocksBefore, 1u) << "200 small buffers, one block";
  buffers.clear();
  EXPECT_EQ(context().deviceBytesInUse(), before);
}

TEST_F(DeviceMemoryTest, LargeImageGetsADedicatedBlockReleasedOnDestroy) {
  const uint64_t reservedBefore = context().deviceBytesReserved();
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  desc.extent = {2048, 2048, 1};  // 64 MiB: over half a block
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  {
    auto image = vk::createImage(state(), desc, "test.large_image");
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_GE(context().deviceBytesReserved() - reservedBefore, 2048u * 2048u * 16u);
  }
  EXPECT_EQ(context().deviceBytesReserved(), reservedBefore);
}

TEST_F(DeviceMemoryTest, UploadMemoryIsMapped) {
  auto buffer = vk::createBuffer(state(), {256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUsage::Upload},
                                 "test.upload");
  ASSERT_TRUE(buffer.ok()) << buffer.error().message;
  ASSERT_NE(buffer->mapped(), nullptr);
  buffer->mapped()[255] = std::byte{42};  // writable to the end
}

TEST_F(DeviceMemoryTest, ZeroSizedBufferIsAnErrorNamingIt) {
  auto buffer = vk::createBuffer(state(), {0, VK_BUFFER_USAGE_TRANSFER_SRC_BIT}, "test.empty");
  ASSERT_FALSE(buffer.ok());
  EXPECT_NE(buffer.error().message.find("test.empty"), std::string::npos) << buffer.error().message;
}

}  // namespace
}  // namespace prism
