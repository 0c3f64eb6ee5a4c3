#include "vk/validation_messenger.hpp"

#include <string>

#include "vk/check.hpp"

namespace prism::vk {

void ValidationMessenger::fillCreateInfo(VkDebugUtilsMessengerCreateInfoEXT& info) {
  info = {VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = &ValidationMessenger::onMessage;
  info.pUserData = this;
}

Status ValidationMessenger::attach(VkInstance instance, PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                   const VkAllocationCallbacks* callbacks) {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      getInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  destroy_ = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      getInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (create == nullptr || destroy_ == nullptr) {
    return Error{"validation messenger: VK_EXT_debug_utils is not enabled on the instance"};
  }
  VkDebugUtilsMessengerCreateInfoEXT info;
  fillCreateInfo(info);
  PRISM_TRY(check(create(instance, &info, callbacks, &messenger_), "vkCreateDebugUtilsMessengerEXT"));
  instance_ = instance;
  callbacks_ = callbacks;
  return {};
}

void ValidationMessenger::detach() {
  if (messenger_ != VK_NULL_HANDLE) destroy_(instance_, messenger_, callbacks_);
  messenger_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

ValidationReport ValidationMessenger::report() const {
  std::lock_guard lock(mutex_);
  return report_;
}

void ValidationMessenger::clear() {
  std::lock_guard lock(mutex_);
  report_ = {};
}

VkBool32 ValidationMessenger::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                        VkDebugUtilsMessageTypeFlagsEXT,
                                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
  auto& messenger = *static_cast<ValidationMessenger*>(self);
  const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  std::string text = error ? "[ERROR] " : "[WARNING] ";
  if (data->pMessageIdName != nullptr) text += std::string(data->pMessageIdName) + ": ";
  if (data->pMessage != nullptr) text += data->pMessage;

  if (messenger.forward_) messenger.forward_(text);
  std::lock_guard lock(messenger.mutex_);
  (error ? messenger.report_.errors : messenger.report_.warnings)++;
  messenger.report_.messages.push_back(std::move(text));
  return VK_FALSE;  // never abort the call: the test decides what a message means
}

}  // namespace prism::vk
