// VkResult -> Status, naming the call; PRISM_TRY to pass errors up.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

#include "prism/result.hpp"
#include "prism/try.hpp"

namespace prism::vk {

const char* resultName(VkResult result);

// "vkCreateImage (image 'cube.env'): VK_ERROR_OUT_OF_DEVICE_MEMORY"
inline Status check(VkResult result, std::string_view call, std::string_view object = {}) {
  if (result == VK_SUCCESS) return {};
  std::string message(call);
  if (!object.empty()) message += " (" + std::string(object) + ")";
  return Error{message + ": " + resultName(result)};
}

}  // namespace prism::vk
