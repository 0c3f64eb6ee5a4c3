#include <gtest/gtest.h>

#include "gpu_fixture.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"

namespace prism {
namespace {

class HeadlessContext : public test::GpuTest {};

TEST_F(HeadlessContext, ReportsLavapipeWithVulkan13) {
  const DeviceInfo& info = context().deviceInfo();
  EXPECT_TRUE(info.lavapipe) << info.name;
  EXPECT_NE(info.name.find("llvmpipe"), std::string::npos) << info.name;
  EXPECT_GE(info.apiVersion, VK_API_VERSION_1_3);
  EXPECT_FALSE(info.driverInfo.empty());
  EXPECT_TRUE(context().headless());
  EXPECT_NE(context().device(), VK_NULL_HANDLE);
  EXPECT_TRUE(state().debugUtils) << "Prism's own contexts always name their objects";
}

TEST_F(HeadlessContext, OneShotSubmissionRuns) {
  int recorded = 0;
  const Status status = vk::submitOneShot(state(), "test.empty", [&](VkCommandBuffer) { ++recorded; });
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(recorded, 1);
}

TEST(HeadlessContextChoice, UnknownDeviceIsAClearError) {
  test::pinLavapipeEnvironment();
  HeadlessContextOptions options;
  options.device = "no-such-gpu-9000";
  const auto context = Context::createHeadless(options);
  ASSERT_FALSE(context.ok());
  const std::string& message = context.error().message;
  EXPECT_NE(message.find("no-such-gpu-9000"), std::string::npos) << message;
  EXPECT_NE(message.find("llvmpipe"), std::string::npos) << "lists the devices seen: " << message;
}

TEST(DeviceRequirementsQuery, NamesVersionAndFeatures) {
  const DeviceRequirements requirements = Context::requirements();
  EXPECT_EQ(requirements.apiVersion, VK_API_VERSION_1_3);
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.features.geometryShader = VK_TRUE;  // a host's own bit stays
  DeviceRequirements::enableFeatures(features, v11, v12, v13);
  EXPECT_TRUE(v12.shaderOutputLayer);
  EXPECT_TRUE(v13.dynamicRendering);
  EXPECT_TRUE(v13.synchronization2);
  EXPECT_TRUE(v13.maintenance4);
  EXPECT_TRUE(v11.multiview);
  EXPECT_TRUE(features.features.geometryShader);
}

}  // namespace
}  // namespace prism
