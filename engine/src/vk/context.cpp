// Context creation: headless (Prism owns instance and device) and from host handles.
#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "vk/check.hpp"
#include "vk/context_state.hpp"
#include "vk/debug_names.hpp"
#include "vk/device_features.hpp"

// The one loader entry point Prism links against; all else goes through Dispatch.
extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance,
                                                                          const char* name);

namespace prism {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string versionString(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) +
         "." + std::to_string(VK_API_VERSION_PATCH(version));
}

bool hasInstanceExtension(const vk::Dispatch& vk, const char* layer, const char* extension) {
  uint32_t count = 0;
  vk.vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vk.vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data());
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, extension) == 0;
  });
}

bool hasLayer(const vk::Dispatch& vk, const char* name) {
  uint32_t count = 0;
  vk.vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vk.vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& layer) { return std::strcmp(layer.layerName, name) == 0; });
}

DeviceInfo describe(const vk::Dispatch& vk, VkPhysicalDevice physicalDevice) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vk.vkGetPhysicalDeviceProperties2(physicalDevice, &properties);
  DeviceInfo info;
  info.name = properties.properties.deviceName;
  info.driverName = driver.driverName;
  info.driverInfo = driver.driverInfo;
  info.apiVersion = properties.properties.apiVersion;
  info.lavapipe =
      driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE || info.name.find("llvmpipe") != std::string::npos;
  return info;
}

// Every feature Prism's passes use, checked against what the device offers.
Status checkFeatures(const vk::Dispatch& vk, VkPhysicalDevice physicalDevice, const std::string& deviceName) {
  if (const std::string missing = vk::missingFeatures(vk::supportedFeatures(vk, physicalDevice));
      !missing.empty())
    return Error{deviceName + ": missing device features: " + missing};
  // The tile tree's walk (irradiance cube) votes and broadcasts across a subgroup.
  VkPhysicalDeviceVulkan11Properties properties11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &properties11};
  vk.vkGetPhysicalDeviceProperties2(physicalDevice, &properties);
  const VkSubgroupFeatureFlags subgroupOperations =
      VK_SUBGROUP_FEATURE_VOTE_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT;
  if (!(properties11.subgroupSupportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
      (properties11.subgroupSupportedOperations & subgroupOperations) != subgroupOperations) {
    return Error{deviceName + ": missing subgroup vote and ballot operations in compute shaders"};
  }
  uint32_t count = 0;
  vk.vkEnumerateDeviceExtensionProperties(physicalDevice, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vk.vkEnumerateDeviceExtensionProperties(physicalDevice, nullptr, &count, extensions.data());
  for (const char* wanted : DeviceRequirements{}.deviceExtensions) {
    const bool found = std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
      return std::strcmp(e.extensionName, wanted) == 0;
    });
    if (!found) return Error{deviceName + ": missing device extension " + wanted};
  }
  return {};
}

std::optional<uint32_t> graphicsComputeFamily(const vk::Dispatch& vk, VkPhysicalDevice device) {
  uint32_t count = 0;
  vk.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vk.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  constexpr VkQueueFlags kNeeded = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t index = 0; index < count; ++index) {
    if ((families[index].queueFlags & kNeeded) == kNeeded) return index;
  }
  return std::nullopt;
}

bool matchesRequest(const DeviceInfo& info, const std::string& request) {
  if (request.empty()) return true;
  if (request == "lavapipe") return info.lavapipe;
  return info.name.find(request) != std::string::npos;
}

Status finishState(vk::ContextState& state) {
  state.vk.vkGetPhysicalDeviceProperties(state.physicalDevice, &state.properties);
  state.vk.vkGetPhysicalDeviceMemoryProperties(state.physicalDevice, &state.memoryProperties);
  state.vk.vkGetDeviceQueue(state.device, state.queueFamilyIndex, state.queueIndex, &state.queue);
  state.memory =
      std::make_unique<vk::DeviceMemory>(state.vk, state.device, state.memoryProperties, state.callbacks);
  state.memory->setBudget(state.memoryBudget);
  // A host's device and queue keep the names the host gave them.
  if (state.ownsDevice) {
    vk::setName(state, state.device, "prism.device");
    vk::setName(state, state.queue, "prism.queue");
  }
  return {};
}

}  // namespace

vk::ContextState::~ContextState() {
  if (device != VK_NULL_HANDLE && ownsDevice) vk.vkDeviceWaitIdle(device);
  if (oneShotPool != VK_NULL_HANDLE) vk.vkDestroyCommandPool(device, oneShotPool, callbacks);
  memory.reset();
  if (!ownsDevice) return;
  if (device != VK_NULL_HANDLE) vk.vkDestroyDevice(device, callbacks);
  if (messenger) messenger->detach();
  if (instance != VK_NULL_HANDLE) vk.vkDestroyInstance(instance, callbacks);
}

void DeviceRequirements::enableFeatures(VkPhysicalDeviceFeatures2& features,
                                        VkPhysicalDeviceVulkan11Features& vulkan11,
                                        VkPhysicalDeviceVulkan12Features& vulkan12,
                                        VkPhysicalDeviceVulkan13Features& vulkan13) {
  features.features.samplerAnisotropy = VK_TRUE;
  features.features.shaderStorageImageExtendedFormats = VK_TRUE;
  features.features.tessellationShader = VK_TRUE;
  features.features.imageCubeArray = VK_TRUE;
  features.features.shaderStorageImageWriteWithoutFormat = VK_TRUE;
  vulkan11.multiview = VK_TRUE;
  vulkan12.shaderOutputLayer = VK_TRUE;
  vulkan13.dynamicRendering = VK_TRUE;
  vulkan13.synchronization2 = VK_TRUE;
  vulkan13.maintenance4 = VK_TRUE;
}

DeviceRequirements Context::requirements() { return DeviceRequirements{}; }

std::span<const DeviceRequirements::Feature> DeviceRequirements::features() {
  return vk::requiredFeatureList();
}

namespace {

// The least address space a headless context runs in, measured with `ulimit -v` on
// lavapipe (its JIT and device memory live in the process): prism-bake and prism-render
// ran at 1,000,000 KiB; at 700,000 allocations failed by name, and below about 650,000
// lavapipe crashed in pipeline creation. Below this, Prism refuses rather than crash.
constexpr uint64_t kMinAddressSpaceBytes = uint64_t(1) << 30;

Status checkAddressSpace() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return {};
  if (uint64_t(limit.rlim_cur) >= kMinAddressSpaceBytes) return {};
  return Error{"the address-space limit (RLIMIT_AS, ulimit -v) is " + std::to_string(limit.rlim_cur >> 20) +
               " MiB; a headless Prism context needs at least " +
               std::to_string(kMinAddressSpaceBytes >> 20) +
               " MiB (a CPU device such as lavapipe keeps its compiler and device memory in the process)"};
}

}  // namespace

Result<Context> Context::createHeadless(const HeadlessContextOptions& options) {
  PRISM_TRY(checkAddressSpace());
  auto state = std::make_unique<vk::ContextState>();
  state->ownsDevice = true;
  state->callbacks = options.allocationCallbacks;
  state->memoryBudget = options.deviceMemoryBudget;
  vk::Dispatch& vk = state->vk;
  PRISM_TRY(vk.loadLoader(&::vkGetInstanceProcAddr));

  // Instance: debug utils whenever the loader has it (Prism's own contexts always
  // name their objects); validation with synchronization validation when asked.
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  state->debugUtils = hasInstanceExtension(vk, nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (state->debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "prism";
  app.pEngineName = "prism";
  app.apiVersion = VK_API_VERSION_1_3;
  instanceInfo.pApplicationInfo = &app;

  const VkValidationFeatureEnableEXT enabledValidation[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT validationFeatures{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{};
  if (options.validation) {
    if (!hasLayer(vk, kValidationLayer)) {
      return Error{std::string(kValidationLayer) +
                   " is not installed (Debian package vulkan-validationlayers)"};
    }
    if (!state->debugUtils) return Error{"validation needs VK_EXT_debug_utils, which the loader lacks"};
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    validationFeatures.enabledValidationFeatureCount = 1;
    validationFeatures.pEnabledValidationFeatures = enabledValidation;
    state->messenger = std::make_unique<vk::ValidationMessenger>();
    state->messenger->forwardTo(options.onValidationMessage);
    state->messenger->fillCreateInfo(messengerInfo);
    messengerInfo.pNext = &validationFeatures;
    instanceInfo.pNext = &messengerInfo;
  }
  instanceInfo.enabledLayerCount = uint32_t(layers.size());
  instanceInfo.ppEnabledLayerNames = layers.data();
  instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  PRISM_TRY(
      vk::check(vk.vkCreateInstance(&instanceInfo, state->callbacks, &state->instance), "vkCreateInstance"));
  PRISM_TRY(vk.loadInstance(state->instance, state->debugUtils));
  if (state->messenger)
    PRISM_TRY(state->messenger->attach(state->instance, vk.vkGetInstanceProcAddr, state->callbacks));

  // Physical device: the first one that matches the request and has what Prism needs.
  std::string request = options.device;
  if (const char* fromEnvironment = std::getenv("PRISM_DEVICE"); request.empty() && fromEnvironment) {
    request = fromEnvironment;
  }
  uint32_t count = 0;
  PRISM_TRY(vk::check(vk.vkEnumeratePhysicalDevices(state->instance, &count, nullptr),
                      "vkEnumeratePhysicalDevices"));
  std::vector<VkPhysicalDevice> devices(count);
  PRISM_TRY(vk::check(vk.vkEnumeratePhysicalDevices(state->instance, &count, devices.data()),
                      "vkEnumeratePhysicalDevices"));
  std::string rejected;
  for (VkPhysicalDevice candidate : devices) {
    DeviceInfo info = describe(vk, candidate);
    std::string why;
    const auto family = graphicsComputeFamily(vk, candidate);
    if (!matchesRequest(info, request)) {
      why = "not '" + request + "'";
    } else if (info.apiVersion < VK_API_VERSION_1_3) {
      why = "Vulkan " + versionString(info.apiVersion) + " < 1.3";
    } else if (!family) {
      why = "no graphics+compute queue";
    } else if (auto features = checkFeatures(vk, candidate, info.name); !features) {
      why = features.error().message;
    } else {
      state->physicalDevice = candidate;
      state->queueFamilyIndex = *family;
      state->info = std::move(info);
      break;
    }
    rejected += "\n  " + info.name + ": " + why;
  }
  if (state->physicalDevice == VK_NULL_HANDLE) {
    return Error{"no suitable Vulkan device" + (request.empty() ? "" : " matching '" + request + "'") +
                 (rejected.empty() ? std::string(" (none enumerated)") : ":" + rejected)};
  }

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = state->queueFamilyIndex;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
  VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &v12};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v11};
  DeviceRequirements::enableFeatures(features, v11, v12, v13);
  const DeviceRequirements requirements;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = uint32_t(requirements.deviceExtensions.size());
  deviceInfo.ppEnabledExtensionNames = requirements.deviceExtensions.data();
  PRISM_TRY(vk::check(vk.vkCreateDevice(state->physicalDevice, &deviceInfo, state->callbacks, &state->device),
                      "vkCreateDevice", state->info.name));
  PRISM_TRY(vk.loadDevice(state->device));
  PRISM_TRY(finishState(*state));

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  poolInfo.queueFamilyIndex = state->queueFamilyIndex;
  PRISM_TRY(vk::check(vk.vkCreateCommandPool(state->device, &poolInfo, state->callbacks, &state->oneShotPool),
                      "vkCreateCommandPool"));
  vk::setName(*state, state->oneShotPool, "prism.one_shot_pool");
  return Context(std::move(state));
}

Result<Context> Context::createFromHost(const HostContextInfo& host) {
  if (host.instance == VK_NULL_HANDLE || host.physicalDevice == VK_NULL_HANDLE ||
      host.device == VK_NULL_HANDLE || host.getInstanceProcAddr == nullptr) {
    return Error{"host context: instance, physicalDevice, device and getInstanceProcAddr are required"};
  }
  if (host.apiVersion < VK_API_VERSION_1_3) {
    return Error{"host context: Prism needs Vulkan 1.3, the host's device is " +
                 versionString(host.apiVersion)};
  }
  auto state = std::make_unique<vk::ContextState>();
  state->instance = host.instance;
  state->physicalDevice = host.physicalDevice;
  state->device = host.device;
  state->queueFamilyIndex = host.queueFamilyIndex;
  state->queueIndex = host.queueIndex;
  state->callbacks = host.allocationCallbacks;
  state->memoryBudget = host.deviceMemoryBudget;
  state->pipelineCache = host.pipelineCache;
  state->debugUtils = host.debugUtilsEnabled;

  vk::Dispatch& vk = state->vk;
  PRISM_TRY(vk.loadLoader(host.getInstanceProcAddr));
  PRISM_TRY(vk.loadInstance(host.instance, host.debugUtilsEnabled));
  state->info = describe(vk, host.physicalDevice);
  PRISM_TRY(checkFeatures(vk, host.physicalDevice, state->info.name));
  // What the host enabled, when it says: every missing one named.
  if (host.enabledFeatureChain != nullptr || host.enabledFeatures != nullptr) {
    const std::string missing =
        vk::missingFeatures(vk::enabledFeatures(host.enabledFeatureChain, host.enabledFeatures));
    if (!missing.empty()) {
      return Error{"host context: the device was created without features Prism needs: " + missing +
                   " (DeviceRequirements::enableFeatures sets them all)"};
    }
  }
  if (!host.enabledExtensions.empty()) {
    for (const char* wanted : DeviceRequirements{}.deviceExtensions) {
      const bool enabled =
          std::any_of(host.enabledExtensions.begin(), host.enabledExtensions.end(),
                      [&](const char* e) { return e != nullptr && std::strcmp(e, wanted) == 0; });
      if (!enabled) {
        return Error{"host context: the device was created without the extension " + std::string(wanted) +
                     " (DeviceRequirements::deviceExtensions lists what Prism needs)"};
      }
    }
  }
  uint32_t familyCount = 0;
  vk.vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &familyCount, nullptr);
  if (host.queueFamilyIndex >= familyCount) {
    return Error{"host context: queue family " + std::to_string(host.queueFamilyIndex) +
                 " does not exist (device has " + std::to_string(familyCount) + ")"};
  }
  PRISM_TRY(vk.loadDevice(host.device));
  PRISM_TRY(finishState(*state));
  return Context(std::move(state));
}

Context::Context(std::unique_ptr<vk::ContextState> state) : state_(std::move(state)) {}
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;
Context::~Context() = default;

bool Context::headless() const { return state_->ownsDevice; }
const DeviceInfo& Context::deviceInfo() const { return state_->info; }
VkDevice Context::device() const { return state_->device; }
VkPhysicalDevice Context::physicalDevice() const { return state_->physicalDevice; }

ValidationReport Context::validationReport() const {
  return state_->messenger ? state_->messenger->report() : ValidationReport{};
}

void Context::clearValidationReport() {
  if (state_->messenger) state_->messenger->clear();
}

uint64_t Context::deviceBytesInUse() const { return state_->memory->bytesInUse(); }
uint64_t Context::deviceBytesReserved() const { return state_->memory->bytesReserved(); }

}  // namespace prism
