#include "vk/debug_names.hpp"

#include <string>

#include "vk/context_state.hpp"

namespace prism::vk {

void setObjectName(vk::ContextState& state, VkObjectType type, uint64_t handle, std::string_view name) {
  if (!state.debugUtils || handle == 0) return;
  const std::string terminated(name);
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = terminated.c_str();
  // Naming is diagnostics only: a failure here must not fail the caller's work.
  (void)state.vk.vkSetDebugUtilsObjectNameEXT(state.device, &info);
}

DebugLabel::DebugLabel(vk::ContextState& state, VkCommandBuffer commands, std::string_view name)
    : state_(state), commands_(commands) {
  if (!state_.debugUtils) return;
  const std::string terminated(name);
  VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  label.pLabelName = terminated.c_str();
  state_.vk.vkCmdBeginDebugUtilsLabelEXT(commands_, &label);
}

DebugLabel::~DebugLabel() {
  if (state_.debugUtils) state_.vk.vkCmdEndDebugUtilsLabelEXT(commands_);
}

}  // namespace prism::vk
