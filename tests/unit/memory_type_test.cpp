#include <gtest/gtest.h>

#include "vk/device_memory.hpp"

namespace prism::vk {
namespace {

// A discrete-GPU-like layout: device-local, host-visible coherent, host cached.
VkPhysicalDeviceMemoryProperties discreteLayout() {
  VkPhysicalDeviceMemoryProperties properties{};
  properties.memoryTypeCount = 3;
  properties.memoryTypes[0].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  properties.memoryTypes[1].propertyFlags =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  properties.memoryTypes[2].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                            VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                            VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
  return properties;
}

TEST(MemoryType, PicksByUsage) {
  const auto properties = discreteLayout();
  EXPECT_EQ(chooseMemoryType(properties, 0b111, MemoryUsage::DeviceLocal), 0u);
  EXPECT_EQ(chooseMemoryType(properties, 0b111, MemoryUsage::Upload), 1u);
  EXPECT_EQ(chooseMemoryType(properties, 0b111, MemoryUsage::Readback), 2u);
}

TEST(MemoryType, RespectsAllowedTypes) {
  const auto properties = discreteLayout();
  EXPECT_EQ(chooseMemoryType(properties, 0b100, MemoryUsage::Upload), 2u);
  EXPECT_EQ(chooseMemoryType(properties, 0b010, MemoryUsage::DeviceLocal), 1u);
  EXPECT_FALSE(chooseMemoryType(properties, 0b001, MemoryUsage::Readback).has_value());
}

TEST(MemoryType, UnifiedMemoryServesEverything) {
  VkPhysicalDeviceMemoryProperties properties{};  // lavapipe-like: one type does all
  properties.memoryTypeCount = 1;
  properties.memoryTypes[0].propertyFlags =
      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
      VK_MEMORY_PROPERTY_HOST_COHERENT_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
  for (auto usage : {MemoryUsage::DeviceLocal, MemoryUsage::Upload, MemoryUsage::Readback}) {
    EXPECT_EQ(chooseMemoryType(properties, 1, usage), 0u);
  }
}

}  // namespace
}  // namespace prism::vk
