#include "vk/device_features.hpp"

#include <vector>

namespace prism::vk {
namespace {

struct Required {
  DeviceRequirements::Feature feature;
  VkBool32& (*field)(CoreFeatures&);
};

#define PRISM_FEATURE(where, member, why)                                       \
  Required {                                                                    \
    {#member, why}, [](CoreFeatures& f) -> VkBool32& { return f.where.member; } \
  }

const Required kRequired[] = {
    PRISM_FEATURE(v13, dynamicRendering, "every graphics pass renders without render pass objects"),
    PRISM_FEATURE(v13, synchronization2, "the frame graph's barriers are VkDependencyInfo"),
    PRISM_FEATURE(v13, maintenance4, "SPIR-V 1.6 compute shaders size their work groups with LocalSizeId"),
    PRISM_FEATURE(v11, multiview, "the cube capture draws six faces in one pass"),
    PRISM_FEATURE(v12, shaderOutputLayer, "the layered cube capture writes gl_Layer"),
    PRISM_FEATURE(core, samplerAnisotropy, "material textures are sampled anisotropically"),
    PRISM_FEATURE(core, tessellationShader, "tessellated displacement mapping"),
    PRISM_FEATURE(core, shaderStorageImageExtendedFormats, "the BRDF LUT is a RG16F storage image"),
    PRISM_FEATURE(core, imageCubeArray, "runtime probe sets (ibl::ProbeSet) are cube arrays"),
    PRISM_FEATURE(core, shaderStorageImageWriteWithoutFormat,
                  "one prefilter pipeline writes float32 and half cubes (ibl/cube_storage.hpp)"),
};

#undef PRISM_FEATURE

}  // namespace

CoreFeatures supportedFeatures(const Dispatch& vk, VkPhysicalDevice physicalDevice) {
  CoreFeatures f;
  f.v12.pNext = &f.v13;
  f.v11.pNext = &f.v12;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f.v11};
  vk.vkGetPhysicalDeviceFeatures2(physicalDevice, &features);
  f.core = features.features;
  f.v11.pNext = f.v12.pNext = f.v13.pNext = nullptr;
  return f;
}

CoreFeatures enabledFeatures(const void* chain, const VkPhysicalDeviceFeatures* enabled) {
  CoreFeatures f;
  if (enabled) f.core = *enabled;
  for (auto* s = static_cast<const VkBaseInStructure*>(chain); s != nullptr; s = s->pNext) {
    switch (s->sType) {
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2:
        f.core = reinterpret_cast<const VkPhysicalDeviceFeatures2*>(s)->features;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES:
        f.v11 = *reinterpret_cast<const VkPhysicalDeviceVulkan11Features*>(s);
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES:
        f.v12 = *reinterpret_cast<const VkPhysicalDeviceVulkan12Features*>(s);
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES:
        f.v13 = *reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(s);
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_FEATURES:
        f.v11.multiview |= reinterpret_cast<const VkPhysicalDeviceMultiviewFeatures*>(s)->multiview;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES:
        f.v13.dynamicRendering |=
            reinterpret_cast<const VkPhysicalDeviceDynamicRenderingFeatures*>(s)->dynamicRendering;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES:
        f.v13.synchronization2 |=
            reinterpret_cast<const VkPhysicalDeviceSynchronization2Features*>(s)->synchronization2;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES:
        f.v13.maintenance4 |= reinterpret_cast<const VkPhysicalDeviceMaintenance4Features*>(s)->maintenance4;
        break;
      default:
        break;
    }
  }
  f.v11.pNext = f.v12.pNext = f.v13.pNext = nullptr;
  return f;
}

std::string missingFeatures(const CoreFeatures& features) {
  CoreFeatures copy = features;
  std::string missing;
  for (const Required& required : kRequired) {
    if (required.field(copy)) continue;
    missing += (missing.empty() ? "" : "; ") + std::string(required.feature.name) + " (" +
               required.feature.why + ")";
  }
  return missing;
}

std::span<const DeviceRequirements::Feature> requiredFeatureList() {
  static const auto list = [] {
    std::vector<DeviceRequirements::Feature> features;
    for (const Required& required : kRequired) features.push_back(required.feature);
    return features;
  }();
  return list;
}

}  // namespace prism::vk
