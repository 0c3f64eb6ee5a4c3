#include "vk/dispatch.hpp"

#include <string>

namespace prism::vk {
namespace {
Error missing(const char* name) {
  return Error{std::string("Vulkan entry point ") + name + " not available from the driver"};
}
}  // namespace

#define PRISM_VK_LOAD(getter, object, name)                   \
  name = reinterpret_cast<PFN_##name>(getter(object, #name)); \
  if (name == nullptr) return missing(#name);

Status Dispatch::loadLoader(PFN_vkGetInstanceProcAddr getInstanceProcAddr) {
  if (getInstanceProcAddr == nullptr) return Error{"vkGetInstanceProcAddr is null"};
  vkGetInstanceProcAddr = getInstanceProcAddr;
#define PRISM_LOAD_LOADER(name) PRISM_VK_LOAD(vkGetInstanceProcAddr, VK_NULL_HANDLE, name)
  PRISM_VK_LOADER_FUNCTIONS(PRISM_LOAD_LOADER)
#undef PRISM_LOAD_LOADER
  return {};
}

Status Dispatch::loadInstance(VkInstance instance, bool debugUtils) {
#define PRISM_LOAD_INSTANCE(name) PRISM_VK_LOAD(vkGetInstanceProcAddr, instance, name)
  PRISM_VK_INSTANCE_FUNCTIONS(PRISM_LOAD_INSTANCE)
  if (debugUtils) {
    PRISM_VK_DEBUG_UTILS_FUNCTIONS(PRISM_LOAD_INSTANCE)
  }
#undef PRISM_LOAD_INSTANCE
  return {};
}

Status Dispatch::loadDevice(VkDevice device) {
#define PRISM_LOAD_DEVICE(name) PRISM_VK_LOAD(vkGetDeviceProcAddr, device, name)
  PRISM_VK_DEVICE_FUNCTIONS(PRISM_LOAD_DEVICE)
#undef PRISM_LOAD_DEVICE
  return {};
}

#undef PRISM_VK_LOAD

}  // namespace prism::vk
