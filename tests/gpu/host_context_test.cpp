// A host engine's view: the test creates its own instance, device, queue and command
// buffer, hands them to Prism, lets Prism record, and submits itself.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gpu_fixture.hpp"
#include "passes/fill_pattern.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"
#include "vk/dispatch.hpp"
#include "vk/validation_messenger.hpp"

extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance,
                                                                          const char* name);

namespace prism {
namespace {

// What a host engine owns; built the way an engine would, with its own messenger.
class HostEngine : public ::testing::Test {
 protected:
  void SetUp() override {
    test::pinLavapipeEnvironment();
    ASSERT_TRUE(vk_.loadLoader(&::vkGetInstanceProcAddr).ok());
    const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
    const VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &sync;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &features};
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = 1;
    instanceInfo.ppEnabledLayerNames = layers;
    instanceInfo.enabledExtensionCount = 2;
    instanceInfo.ppEnabledExtensionNames = extensions;
    ASSERT_EQ(vk_.vkCreateInstance(&instanceInfo, nullptr, &instance_), VK_SUCCESS);
    ASSERT_TRUE(vk_.loadInstance(instance_, true).ok());
    ASSERT_TRUE(messenger_.attach(instance_, vk_.vkGetInstanceProcAddr).ok());

    uint32_t count = 0;
    vk_.vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vk_.vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    for (VkPhysicalDevice device : devices) {
      VkPhysicalDeviceProperties properties;
      vk_.vkGetPhysicalDeviceProperties(device, &properties);
      if (std::strstr(properties.deviceName, "llvmpipe")) physicalDevice_ = device;
    }
    ASSERT_NE(physicalDevice_, VK_NULL_HANDLE) << "lavapipe not found";

    // The host enables what Prism asks for, next to its own features.
    VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
    VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &v12};
    VkPhysicalDeviceFeatures2 deviceFeatures{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v11};
    DeviceRequirements::enableFeatures(deviceFeatures, v11, v12, v13);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = 0;  // lavapipe's one family does graphics + compute
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    const DeviceRequirements requirements = Context::requirements();
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &deviceFeatures};
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.enabledExtensionCount = uint32_t(requirements.deviceExtensions.size());
    deviceInfo.ppEnabledExtensionNames = requirements.deviceExtensions.data();
    ASSERT_EQ(vk_.vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, &device_), VK_SUCCESS);
    ASSERT_TRUE(vk_.loadDevice(device_).ok());
    vk_.vkGetDeviceQueue(device_, 0, 0, &queue_);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    ASSERT_EQ(vk_.vkCreateCommandPool(device_, &poolInfo, nullptr, &pool_), VK_SUCCESS);
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool_;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    ASSERT_EQ(vk_.vkAllocateCommandBuffers(device_, &allocate, &commands_), VK_SUCCESS);
  }

  void TearDown() override {
    if (device_ != VK_NULL_HANDLE) {
      vk_.vkDeviceWaitIdle(device_);
      vk_.vkDestroyCommandPool(device_, pool_, nullptr);
      vk_.vkDestroyDevice(device_, nullptr);
    }
    const ValidationReport report = messenger_.report();
    EXPECT_EQ(report.errors + report.warnings, 0u) << test::describe(report);
    messenger_.detach();
    if (instance_ != VK_NULL_HANDLE) vk_.vkDestroyInstance(instance_, nullptr);
  }

  HostContextInfo hostInfo() const {
    HostContextInfo info;
    info.instance = instance_;
    info.physicalDevice = physicalDevice_;
    info.device = device_;
    info.queueFamilyIndex = 0;
    info.getInstanceProcAddr = &::vkGetInstanceProcAddr;
    info.debugUtilsEnabled = true;
    return info;
  }

  void submitAndWait() {
    VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    commandInfo.commandBuffer = commands_;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &commandInfo;
    ASSERT_EQ(vk_.vkQueueSubmit2(queue_, 1, &submit, VK_NULL_HANDLE), VK_SUCCESS);
    ASSERT_EQ(vk_.vkQueueWaitIdle(queue_), VK_SUCCESS);
  }

  vk::Dispatch vk_;
  vk::ValidationMessenger messenger_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
};

TEST_F(HostEngine, PrismRecordsIntoTheHostsCommandBuffer) {
  auto context = Context::createFromHost(hostInfo());
  ASSERT_TRUE(context.ok()) << context.error().message;
  EXPECT_FALSE(context->headless());
  EXPECT_EQ(context->device(), device_);
  vk::ContextState& state = vk::stateOf(*context);

  constexpr uint32_t kSize = 16, kSeed = 7;
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R32G32B32A32_UINT;
  desc.extent = {kSize, kSize, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state, desc, "host_test.pattern");
  ASSERT_TRUE(image.ok()) << image.error().message;
  auto view = vk::createImageView(state, *image, "host_test.pattern.view");
  ASSERT_TRUE(view.ok());
  auto readback = vk::createBuffer(
      state, {kSize * kSize * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
      "host_test.readback");
  ASSERT_TRUE(readback.ok()) << readback.error().message;
  auto fill = passes::FillPattern::create(state);
  ASSERT_TRUE(fill.ok()) << fill.error().message;

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vk_.vkBeginCommandBuffer(commands_, &begin), VK_SUCCESS);
  const ResourceState storage{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
  const ResourceState copySource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_TRANSFER_READ_BIT};
  vk::imageBarrier(state, commands_, image->get(), vk::wholeRange(*image), {}, storage);
  fill->record(commands_, view->get(), {kSize, kSize}, kSeed);
  vk::imageBarrier(state, commands_, image->get(), vk::wholeRange(*image), storage, copySource);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {kSize, kSize, 1};
  vk_.vkCmdCopyImageToBuffer(commands_, image->get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback->get(),
                             1, &region);
  vk::transferToHostBarrier(state, commands_);
  ASSERT_EQ(vk_.vkEndCommandBuffer(commands_), VK_SUCCESS);
  submitAndWait();

  const auto* words = reinterpret_cast<const uint32_t*>(readback->mapped());
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const auto want = passes::fillPatternTexel(x, y, kSeed);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(words[(y * kSize + x) * 4 + c], want[c]) << x << "," << y;
    }
  }
}

TEST_F(HostEngine, HostContextNeverSubmits) {
  auto context = Context::createFromHost(hostInfo());
  ASSERT_TRUE(context.ok()) << context.error().message;
  const Status status = vk::submitOneShot(vk::stateOf(*context), "host_test.submit", [](VkCommandBuffer) {});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("headless"), std::string::npos) << status.error().message;
}

TEST_F(HostEngine, RejectsIncompleteOrOldHandles) {
  HostContextInfo missing = hostInfo();
  missing.device = VK_NULL_HANDLE;
  EXPECT_FALSE(Context::createFromHost(missing).ok());
  HostContextInfo old = hostInfo();
  old.apiVersion = VK_API_VERSION_1_2;
  const auto result = Context::createFromHost(old);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("1.3"), std::string::npos) << result.error().message;
}

}  // namespace
}  // namespace prism
