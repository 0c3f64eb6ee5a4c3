#include "vk/device_memory.hpp"

#include <bit>
#include <string>

#include "vk/check.hpp"
#include "vk/dispatch.hpp"

namespace prism::vk {
namespace {

struct UsageFlags {
  VkMemoryPropertyFlags required;
  VkMemoryPropertyFlags preferred;
  VkMemoryPropertyFlags avoided;
};

UsageFlags flagsFor(MemoryUsage usage) {
  switch (usage) {
    case MemoryUsage::DeviceLocal:
      return {0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT};
    case MemoryUsage::Upload:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, 0,
              VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
    case MemoryUsage::Readback:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_HOST_CACHED_BIT, 0};
  }
  return {};
}

}  // namespace

std::optional<uint32_t> chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties,
                                         uint32_t allowedTypes, MemoryUsage usage) {
  const UsageFlags flags = flagsFor(usage);
  std::optional<uint32_t> best;
  int bestScore = 0;
  for (uint32_t type = 0; type < properties.memoryTypeCount; ++type) {
    if ((allowedTypes & (1u << type)) == 0) continue;
    const VkMemoryPropertyFlags have = properties.memoryTypes[type].propertyFlags;
    if ((have & flags.required) != flags.required) continue;
    const int score = 2 * std::popcount(have & flags.preferred) - std::popcount(have & flags.avoided);
    if (!best || score > bestScore) {
      best = type;
      bestScore = score;
    }
  }
  return best;
}

DeviceMemory::DeviceMemory(const Dispatch& vk, VkDevice device,
                           const VkPhysicalDeviceMemoryProperties& properties,
                           const VkAllocationCallbacks* callbacks, VkDeviceSize blockSize)
    : vk_(vk), device_(device), properties_(properties), callbacks_(callbacks), blockSize_(blockSize) {}

DeviceMemory::~DeviceMemory() {
  for (Block& block : blocks_) {
    if (block.memory != VK_NULL_HANDLE) vk_.vkFreeMemory(device_, block.memory, callbacks_);
  }
}

Result<uint32_t> DeviceMemory::newBlock(uint32_t memoryType, ResourceTiling tiling, VkDeviceSize size,
                                        bool dedicated) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = size;
  info.memoryTypeIndex = memoryType;
  Block block;
  PRISM_TRY(check(vk_.vkAllocateMemory(device_, &info, callbacks_, &block.memory), "vkAllocateMemory",
                  std::to_string(size) + " bytes, type " + std::to_string(memoryType)));
  if (properties_.memoryTypes[memoryType].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
    void* mapped = nullptr;
    if (auto status =
            check(vk_.vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
        !status) {
      vk_.vkFreeMemory(device_, block.memory, callbacks_);
      return status.error();
    }
    block.mapped = static_cast<std::byte*>(mapped);
  }
  block.memoryType = memoryType;
  block.tiling = tiling;
  block.dedicated = dedicated;
  block.ranges = RangeAllocator(size);

  for (uint32_t index = 0; index < blocks_.size(); ++index) {
    if (blocks_[index].memory == VK_NULL_HANDLE) {
      blocks_[index] = std::move(block);
      return index;
    }
  }
  blocks_.push_back(std::move(block));
  return uint32_t(blocks_.size() - 1);
}

Result<MemoryAllocation> DeviceMemory::allocate(const VkMemoryRequirements& requirements, MemoryUsage usage,
                                                ResourceTiling tiling) {
  const auto memoryType = chooseMemoryType(properties_, requirements.memoryTypeBits, usage);
  if (!memoryType) {
    return Error{"no memory type fits the resource (allowed type mask " +
                 std::to_string(requirements.memoryTypeBits) + ")"};
  }
  // Large resources get a block of their own, so they never strand a shared block.
  const bool dedicated = requirements.size > blockSize_ / 2;

  auto place = [&](uint32_t index) -> std::optional<MemoryAllocation> {
    Block& block = blocks_[index];
    const auto offset = block.ranges.allocate(requirements.size, requirements.alignment);
    if (!offset) return std::nullopt;
    bytesInUse_ += requirements.size;
    return MemoryAllocation{block.memory, *offset, requirements.size,
                            block.mapped ? block.mapped + *offset : nullptr, index};
  };

  if (!dedicated) {
    for (uint32_t index = 0; index < blocks_.size(); ++index) {
      const Block& block = blocks_[index];
      if (block.memory == VK_NULL_HANDLE || block.dedicated || block.memoryType != *memoryType ||
          block.tiling != tiling) {
        continue;
      }
      if (auto allocation = place(index)) return *allocation;
    }
  }
  PRISM_TRY_ASSIGN(const uint32_t index,
                   newBlock(*memoryType, tiling, dedicated ? requirements.size : blockSize_, dedicated));
  if (auto allocation = place(index)) return *allocation;
  return Error{"device memory: a fresh block could not hold " + std::to_string(requirements.size) + " bytes"};
}

void DeviceMemory::free(const MemoryAllocation& allocation) {
  if (!allocation.valid()) return;
  Block& block = blocks_[allocation.blockIndex];
  block.ranges.free(allocation.offset, allocation.size);
  bytesInUse_ -= allocation.size;
  // Dedicated blocks go at once; shared blocks stay for reuse until the context ends.
  if (block.dedicated) {
    vk_.vkFreeMemory(device_, block.memory, callbacks_);
    block = Block{};
  }
}

uint64_t DeviceMemory::bytesReserved() const {
  uint64_t total = 0;
  for (const Block& block : blocks_) total += block.ranges.capacity();
  return total;
}

size_t DeviceMemory::blockCount() const {
  size_t count = 0;
  for (const Block& block : blocks_) count += block.memory != VK_NULL_HANDLE;
  return count;
}

}  // namespace prism::vk
