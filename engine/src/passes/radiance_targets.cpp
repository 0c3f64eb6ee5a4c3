#include "passes/radiance_targets.hpp"

#include "vk/formats.hpp"

namespace prism::passes {
namespace {

constexpr VkFormat kTargets[] = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R16G16B16A16_SFLOAT,
                                 VK_FORMAT_B10G11R11_UFLOAT_PACK32};

}  // namespace

std::optional<uint32_t> radianceTargetCode(VkFormat format) {
  for (uint32_t code = 0; code < std::size(kTargets); ++code) {
    if (kTargets[code] == format) return code;
  }
  return std::nullopt;
}

VkFormat radianceTargetFormat(uint32_t code) { return code < std::size(kTargets) ? kTargets[code] : kTargets[0]; }

const char* radianceTargetSuffix(uint32_t code) { return code == 1 ? ".rgba16f" : code == 2 ? ".b10g11r11" : ""; }

std::string radianceTargetProblem(VkFormat format) {
  if (radianceTargetCode(format)) return {};
  return "colour target " + vk::formatName(format) + ": expected " + vk::formatName(kTargets[0]) + ", " +
         vk::formatName(kTargets[1]) + " or " + vk::formatName(kTargets[2]);
}

}  // namespace prism::passes
