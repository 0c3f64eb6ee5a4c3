#include "window_device.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "prism/context.hpp"

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
  static_cast<WindowDevice*>(user)->validationMessages++;
  std::fprintf(stderr, "prism-viewer: validation: %s\n", data->pMessage);
  return VK_FALSE;
}

bool canPresent(VkPhysicalDevice device, VkSurfaceKHR surface, uint32_t& family) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (family = 0; family < count; ++family) {
    VkBool32 present = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(device, family, surface, &present);
    if ((families[family].queueFlags & wanted) == wanted && present) return true;
  }
  return false;
}

}  // namespace

void check(VkResult result, const char* what) {
  if (result == VK_SUCCESS) return;
  std::fprintf(stderr, "prism-viewer: %s failed (VkResult %d)\n", what, int(result));
  std::exit(1);
}

std::string WindowDevice::create(GLFWwindow* window, bool withValidation, const std::string& deviceName) {
  validation = withValidation;
  uint32_t glfwCount = 0;
  const char** glfwExtensions = glfwGetRequiredInstanceExtensions(&glfwCount);
  if (glfwExtensions == nullptr) return "GLFW found no Vulkan window-system extensions";
  std::vector<const char*> extensions(glfwExtensions, glfwExtensions + glfwCount);
  extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);  // object names, pass labels
  const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
  const VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync;
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = onMessage;
  messengerInfo.pUserData = this;
  features.pNext = &messengerInfo;  // the messenger also sees instance creation
  if (validation) {
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    // Layer 1.3.239 takes cross-submission synchronization validation (frames in flight)
    // from the environment only.
    setenv("VK_LAYER_ENABLES", "VALIDATION_CHECK_ENABLE_SYNCHRONIZATION_VALIDATION_QUEUE_SUBMIT", 0);
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "prism-viewer";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, validation ? &features : nullptr};
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledLayerCount = validation ? 1 : 0;
  instanceInfo.ppEnabledLayerNames = layers;
  instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  if (vkCreateInstance(&instanceInfo, nullptr, &instance) != VK_SUCCESS)
    return validation ? "vkCreateInstance with VK_LAYER_KHRONOS_validation (package vulkan-validationlayers)"
                      : "vkCreateInstance with the window system's surface extensions";
  if (validation) {
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    check(createMessenger(instance, &messengerInfo, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT");
  }
  if (glfwCreateWindowSurface(instance, window, nullptr, &surface) != VK_SUCCESS)
    return "glfwCreateWindowSurface: the window has no Vulkan surface";

  // As Prism's headless contexts: --device, else PRISM_DEVICE; "lavapipe" is Mesa's llvmpipe.
  std::string wanted = deviceName;
  if (const char* environment = std::getenv("PRISM_DEVICE"); wanted.empty() && environment != nullptr)
    wanted = environment;
  if (wanted == "lavapipe") wanted = "llvmpipe";
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    const bool named = wanted.empty() || std::strstr(properties.deviceName, wanted.c_str()) != nullptr;
    if (named && properties.apiVersion >= VK_API_VERSION_1_3 && canPresent(candidate, surface, queueFamily)) {
      physicalDevice = candidate;
      break;
    }
  }
  if (physicalDevice == VK_NULL_HANDLE)
    return "no Vulkan 1.3 device" + (wanted.empty() ? "" : " named like '" + wanted + "'") +
           " can present to this window";

  // The viewer's own features are none: Prism's set on top.
  prism::DeviceRequirements::enableFeatures(enabledFeatures, enabled11, enabled12, enabled13);
  enabledExtensions = prism::Context::requirements().deviceExtensions;
  enabledExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enabledFeatures};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = uint32_t(enabledExtensions.size());
  deviceInfo.ppEnabledExtensionNames = enabledExtensions.data();
  if (vkCreateDevice(physicalDevice, &deviceInfo, nullptr, &device) != VK_SUCCESS)
    return "vkCreateDevice with Prism's requirements and VK_KHR_swapchain";
  vkGetDeviceQueue(device, queueFamily, 0, &queue);
  setObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily;
  check(vkCreateCommandPool(device, &poolInfo, nullptr, &commandPool), "vkCreateCommandPool");
  nameObject(*this, VK_OBJECT_TYPE_COMMAND_POOL, uint64_t(commandPool), "viewer.commands");
  return {};
}

void WindowDevice::destroy() {
  if (device != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device);
    vkDestroyCommandPool(device, commandPool, nullptr);
    vkDestroyDevice(device, nullptr);
  }
  if (surface != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance, surface, nullptr);
  if (messenger != VK_NULL_HANDLE) {
    auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroyMessenger(instance, messenger, nullptr);
  }
  if (instance != VK_NULL_HANDLE) vkDestroyInstance(instance, nullptr);
  device = VK_NULL_HANDLE, surface = VK_NULL_HANDLE, messenger = VK_NULL_HANDLE, instance = VK_NULL_HANDLE;
}

uint32_t WindowDevice::memoryType(uint32_t allowed, VkMemoryPropertyFlags properties) const {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physicalDevice, &memory);
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & properties) == properties) return i;
  }
  std::fprintf(stderr, "prism-viewer: no memory type with properties 0x%x\n", properties);
  std::exit(1);
}

MappedBuffer createMappedBuffer(const WindowDevice& device, VkDeviceSize size, VkBufferUsageFlags usage,
                                const char* name) {
  MappedBuffer buffer;
  buffer.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  check(vkCreateBuffer(device.device, &info, nullptr, &buffer.buffer), "vkCreateBuffer");
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device.device, buffer.buffer, &requirements);
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = device.memoryType(
      requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkAllocateMemory(device.device, &allocate, nullptr, &buffer.memory), "vkAllocateMemory");
  check(vkBindBufferMemory(device.device, buffer.buffer, buffer.memory, 0), "vkBindBufferMemory");
  check(vkMapMemory(device.device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped), "vkMapMemory");
  nameObject(device, VK_OBJECT_TYPE_BUFFER, uint64_t(buffer.buffer), name);
  return buffer;
}

void destroyBuffer(const WindowDevice& device, MappedBuffer& buffer) {
  if (buffer.buffer == VK_NULL_HANDLE) return;
  vkDestroyBuffer(device.device, buffer.buffer, nullptr);
  vkFreeMemory(device.device, buffer.memory, nullptr);
  buffer = {};
}

void nameObject(const WindowDevice& device, VkObjectType type, uint64_t handle, const char* name) {
  if (device.setObjectName == nullptr) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name;
  device.setObjectName(device.device, &info);
}

void submitAndWait(const WindowDevice& device, const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = device.commandPool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(device.device, &allocate, &commands), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(commands, &begin), "vkBeginCommandBuffer");
  record(commands);
  check(vkEndCommandBuffer(commands), "vkEndCommandBuffer");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  check(vkQueueSubmit(device.queue, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit");
  check(vkQueueWaitIdle(device.queue), "vkQueueWaitIdle");
  vkFreeCommandBuffers(device.device, device.commandPool, 1, &commands);
}
