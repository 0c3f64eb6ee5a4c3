#include "vk/device_memory.hpp"

#include <algorithm>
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
  const bool injectedFailure = failAfter_ && *failAfter_ == 0;
  if (failAfter_) failAfter_ = injectedFailure ? std::nullopt : std::optional(*failAfter_ - 1);
  const VkResult result = injectedFailure ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                                          : vk_.vkAllocateMemory(device_, &info, callbacks_, &block.memory);
  PRISM_TRY(
      check(result, "vkAllocateMemory", std::to_string(size) + " bytes, type " + std::to_string(memoryType)));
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
                                                ResourceTiling tiling, std::string_view what) {
  const auto memoryType = chooseMemoryType(properties_, requirements.memoryTypeBits, usage);
  if (!memoryType) {
    return Error{std::string(what) + ": no memory type fits it (allowed type mask " +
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
  VkDeviceSize blockSize = dedicated ? requirements.size : blockSize_;
  if (budget_ != 0) {
    const uint64_t left = budget_ - std::min(budget_, bytesReserved());
    if (requirements.size > left) {
      return Error{std::string(what) + ": " + std::to_string(requirements.size) +
                   " bytes of device memory would exceed the budget of " + std::to_string(budget_) +
                   " bytes (" + std::to_string(bytesReserved()) + " reserved, " +
                   std::to_string(bytesInUse_) + " in use)"};
    }
    // Under a budget a shared block takes at most a quarter of it, so that one memory
    // type's first block does not take what the others need.
    blockSize =
        std::min<VkDeviceSize>({blockSize, std::max<VkDeviceSize>(requirements.size, budget_ / 4), left});
  }
  auto index = newBlock(*memoryType, tiling, blockSize, dedicated);
  if (!index) return Error{std::string(what) + ": " + index.error().message};
  if (auto allocation = place(*index)) return *allocation;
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
