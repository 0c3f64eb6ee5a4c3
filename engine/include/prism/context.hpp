// prism::Context: the Vulkan device Prism works on, made headless (Prism owns the
// instance and device: samples, tests, bake tools) or from a host engine's handles
// (the host owns everything; Prism records into command buffers it is given).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "prism/result.hpp"

namespace prism {

namespace vk {
struct ContextState;  // what a Context holds: Prism-internal
}

// What a host must enable on its VkDevice before handing it to Prism.
// Also required, and checked at context creation (they are properties, not features to
// enable): subgroup vote and ballot operations in compute shaders.
struct DeviceRequirements {
  uint32_t apiVersion = VK_API_VERSION_1_3;
  // Push descriptors: passes bind per dispatch and keep no descriptor pools.
  std::vector<const char*> deviceExtensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};

  struct Feature {
    const char* name;  // the VkPhysicalDevice*Features member
    const char* why;   // what of Prism needs it
  };
  // Every feature enableFeatures sets, with why.
  static std::span<const Feature> features();

  // Sets Prism's required feature bits in the host's feature structs (leaving the
  // host's own bits alone); chain them into VkDeviceCreateInfo as usual, and give the same
  // chain to createFromHost (HostContextInfo::enabledFeatureChain).
  static void enableFeatures(VkPhysicalDeviceFeatures2& features, VkPhysicalDeviceVulkan11Features& vulkan11,
                             VkPhysicalDeviceVulkan12Features& vulkan12,
                             VkPhysicalDeviceVulkan13Features& vulkan13);
};

struct HeadlessContextOptions {
  // VK_LAYER_KHRONOS_validation with synchronization validation, counted by a
  // messenger (see Context::validationReport).
  bool validation = false;
  // Each validation message as it arrives ("[ERROR] VUID-...: text"), also those of the
  // context's destruction (the object tracker names any object left alive then), which
  // validationReport() can no longer show. Called from any thread.
  std::function<void(const std::string&)> onValidationMessage;
  // Device choice: "lavapipe" or a substring of the device name; empty means the
  // PRISM_DEVICE environment variable, and failing that the first suitable device.
  std::string device;
  // Host memory for the instance, the device and every object Prism creates on them.
  const VkAllocationCallbacks* allocationCallbacks = nullptr;
  // The most device memory Prism may reserve, in bytes (0: no cap). An allocation past it
  // fails the call that needed it (compile, execute, an upload) with an error naming the
  // resource and the budget; the context stays usable for smaller work.
  uint64_t deviceMemoryBudget = 0;
};

struct HostContextInfo {
  uint32_t apiVersion = VK_API_VERSION_1_3;  // the version the host created its device with
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queueFamilyIndex = 0;  // graphics + compute family Prism records for
  uint32_t queueIndex = 0;
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
  const VkAllocationCallbacks* allocationCallbacks = nullptr;
  VkPipelineCache pipelineCache = VK_NULL_HANDLE;
  bool debugUtilsEnabled = false;  // VK_EXT_debug_utils enabled on the instance
  uint64_t deviceMemoryBudget = 0;  // as HeadlessContextOptions::deviceMemoryBudget
  // What the host enabled, exactly as it gave vkCreateDevice (Vulkan cannot be asked
  // afterwards): VkDeviceCreateInfo's pNext chain and pEnabledFeatures, and its enabled
  // extensions. createFromHost names each required feature or extension missing there;
  // without them it can only check that the device supports them, and a pipeline using
  // a feature the host left out fails without naming why.
  const void* enabledFeatureChain = nullptr;
  const VkPhysicalDeviceFeatures* enabledFeatures = nullptr;
  std::vector<const char*> enabledExtensions;
};

struct DeviceInfo {
  std::string name;
  std::string driverName;
  std::string driverInfo;
  uint32_t apiVersion = 0;
  bool lavapipe = false;
};

struct ValidationReport {
  uint32_t errors = 0;
  uint32_t warnings = 0;
  std::vector<std::string> messages;  // "[ERROR] VUID-...: text", oldest first
};

class Context {
 public:
  static Result<Context> createHeadless(const HeadlessContextOptions& options = {});
  static Result<Context> createFromHost(const HostContextInfo& info);
  static DeviceRequirements requirements();

  Context(Context&&) noexcept;
  Context& operator=(Context&&) noexcept;
  ~Context();

  bool headless() const;
  const DeviceInfo& deviceInfo() const;
  VkDevice device() const;
  VkPhysicalDevice physicalDevice() const;

  // Messages seen by Prism's own messenger (headless with validation); a host
  // context reports nothing here: the host's messenger sees the messages.
  ValidationReport validationReport() const;
  void clearValidationReport();

  // Device memory Prism has handed out to live resources, and reserved in blocks.
  uint64_t deviceBytesInUse() const;
  uint64_t deviceBytesReserved() const;

 private:
  friend struct ContextAccess;  // Prism's own layers reach the device state through it
  explicit Context(std::unique_ptr<vk::ContextState> state);
  std::unique_ptr<vk::ContextState> state_;
};

}  // namespace prism
