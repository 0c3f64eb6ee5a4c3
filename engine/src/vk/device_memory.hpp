// Device memory: blocks per memory type, sub-allocated (Vulkan limits allocation
// counts; VMA is not packaged here). Buffers and images live in separate blocks, which
// keeps bufferImageGranularity satisfied without tracking neighbours. Host-visible
// blocks are mapped once, for their whole life.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "prism/result.hpp"
#include "vk/range_allocator.hpp"

namespace prism::vk {

struct Dispatch;

enum class MemoryUsage {
  DeviceLocal,  // GPU-only resources
  Upload,       // CPU writes, GPU reads (staging, uniforms)
  Readback,     // GPU writes, CPU reads
};

enum class ResourceTiling { Linear, Optimal };  // buffers vs. optimal-tiling images

struct MemoryAllocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  std::byte* mapped = nullptr;  // at `offset`, for host-visible memory
  uint32_t blockIndex = 0;
  bool valid() const { return memory != VK_NULL_HANDLE; }
};

// Picks the memory type for `usage` among `allowedTypes` (VkMemoryRequirements bits):
// required flags first, then the best match of preferred ones. Exposed for tests.
std::optional<uint32_t> chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties,
                                         uint32_t allowedTypes, MemoryUsage usage);

class DeviceMemory {
 public:
  static constexpr VkDeviceSize kDefaultBlockSize = 64ull << 20;

  DeviceMemory(const Dispatch& vk, VkDevice device, const VkPhysicalDeviceMemoryProperties& properties,
               const VkAllocationCallbacks* callbacks, VkDeviceSize blockSize = kDefaultBlockSize);
  ~DeviceMemory();
  DeviceMemory(const DeviceMemory&) = delete;
  DeviceMemory& operator=(const DeviceMemory&) = delete;

  // `what` names the resource in errors ("image 'probe.specular'").
  Result<MemoryAllocation> allocate(const VkMemoryRequirements& requirements, MemoryUsage usage,
                                    ResourceTiling tiling, std::string_view what);
  void free(const MemoryAllocation& allocation);

  uint64_t bytesInUse() const { return bytesInUse_; }
  uint64_t bytesReserved() const;
  size_t blockCount() const;

  // At most `bytes` of device memory reserved in blocks (0: no cap). Under a budget a new
  // shared block is at most a quarter of it (or what is left); an allocation that does not
  // fit is an error naming the resource and the budget.
  void setBudget(uint64_t bytes) { budget_ = bytes; }
  uint64_t budget() const { return budget_; }
  // Testing: the vkAllocateMemory call after `calls` more succeeds fails as if the device
  // were out of memory (VK_ERROR_OUT_OF_DEVICE_MEMORY); lavapipe itself never fails.
  void failAllocationAfter(uint32_t calls) { failAfter_ = calls; }

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    std::byte* mapped = nullptr;
    uint32_t memoryType = 0;
    ResourceTiling tiling = ResourceTiling::Linear;
    bool dedicated = false;
    RangeAllocator ranges{0};
  };
  Result<uint32_t> newBlock(uint32_t memoryType, ResourceTiling tiling, VkDeviceSize size, bool dedicated);

  const Dispatch& vk_;
  VkDevice device_;
  VkPhysicalDeviceMemoryProperties properties_;
  const VkAllocationCallbacks* callbacks_;
  VkDeviceSize blockSize_;
  std::vector<Block> blocks_;  // freed blocks stay as empty slots (indices are stable)
  uint64_t bytesInUse_ = 0;
  uint64_t budget_ = 0;
  std::optional<uint32_t> failAfter_;
};

}  // namespace prism::vk
