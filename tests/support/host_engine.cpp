#include "host_engine.hpp"

#include <cstdlib>
#include <cstring>

#include "gpu_fixture.hpp"

extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance,
                                                                          const char* name);

namespace prism::test {

void HostEngine::SetUp() {
  pinLavapipeEnvironment();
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
  // Synchronization validation across submissions (frames in flight) has no
  // VkValidationFeatureEnableEXT in layer 1.3.239; the layer reads it from the environment
  // when the instance is made.
  setenv("VK_LAYER_ENABLES", "VALIDATION_CHECK_ENABLE_SYNCHRONIZATION_VALIDATION_QUEUE_SUBMIT", 1);
  const VkResult created = vk_.vkCreateInstance(&instanceInfo, nullptr, &instance_);
  unsetenv("VK_LAYER_ENABLES");
  ASSERT_EQ(created, VK_SUCCESS);
  ASSERT_TRUE(vk_.loadInstance(instance_, true).ok());
  ASSERT_TRUE(messenger_.attach(instance_, vk_.vkGetInstanceProcAddr, nullptr).ok());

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

  // The host enables what Prism asks for, next to its own features (timeline semaphores:
  // the host's frame pacing).
  DeviceRequirements::enableFeatures(features_, v11_, v12_, v13_);
  v12_.timelineSemaphore = VK_TRUE;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = 0;  // lavapipe's one family does graphics + compute
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  const DeviceRequirements requirements = Context::requirements();
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features_};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = uint32_t(requirements.deviceExtensions.size());
  deviceInfo.ppEnabledExtensionNames = requirements.deviceExtensions.data();
  ASSERT_EQ(vk_.vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, &device_), VK_SUCCESS);
  ASSERT_TRUE(vk_.loadDevice(device_).ok());
  vk_.vkGetDeviceQueue(device_, 0, 0, &queue_);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;  // re-recorded each frame
  ASSERT_EQ(vk_.vkCreateCommandPool(device_, &poolInfo, nullptr, &pool_), VK_SUCCESS);
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool_;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = kCommandBuffers;
  commandBuffers_.resize(kCommandBuffers);
  ASSERT_EQ(vk_.vkAllocateCommandBuffers(device_, &allocate, commandBuffers_.data()), VK_SUCCESS);
  commands_ = commandBuffers_[0];
}

void HostEngine::TearDown() {
  if (device_ != VK_NULL_HANDLE) {
    vk_.vkDeviceWaitIdle(device_);
    vk_.vkDestroyCommandPool(device_, pool_, nullptr);
    vk_.vkDestroyDevice(device_, nullptr);
  }
  const ValidationReport report = messenger_.report();
  EXPECT_EQ(report.errors + report.warnings, 0u) << describe(report);
  messenger_.detach();
  if (instance_ != VK_NULL_HANDLE) vk_.vkDestroyInstance(instance_, nullptr);
}

HostContextInfo HostEngine::hostInfo() const {
  HostContextInfo info;
  info.instance = instance_;
  info.physicalDevice = physicalDevice_;
  info.device = device_;
  info.queueFamilyIndex = 0;
  info.getInstanceProcAddr = &::vkGetInstanceProcAddr;
  info.debugUtilsEnabled = true;
  info.enabledFeatureChain = &features_;
  info.enabledExtensions = Context::requirements().deviceExtensions;
  return info;
}

void HostEngine::submitAndWait(uint32_t index) {
  VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  commandInfo.commandBuffer = commandBuffers_[index];
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &commandInfo;
  ASSERT_EQ(vk_.vkQueueSubmit2(queue_, 1, &submit, VK_NULL_HANDLE), VK_SUCCESS);
  ASSERT_EQ(vk_.vkQueueWaitIdle(queue_), VK_SUCCESS);
}

}  // namespace prism::test
