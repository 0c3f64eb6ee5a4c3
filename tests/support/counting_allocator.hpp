// VkAllocationCallbacks that count what is live: every host allocation Vulkan made
// through them (and so every one Prism made on a context given them) must be freed.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <mutex>
#include <unordered_map>

namespace prism::test {

class CountingAllocator {
 public:
  CountingAllocator();
  CountingAllocator(const CountingAllocator&) = delete;
  CountingAllocator& operator=(const CountingAllocator&) = delete;

  const VkAllocationCallbacks* callbacks() const { return &callbacks_; }
  size_t liveAllocations() const;
  uint64_t liveBytes() const;
  uint64_t totalAllocations() const;  // ever made: proves the callbacks were used

 private:
  static void* VKAPI_CALL allocate(void* self, size_t size, size_t alignment, VkSystemAllocationScope);
  static void* VKAPI_CALL reallocate(void* self, void* original, size_t size, size_t alignment,
                                     VkSystemAllocationScope scope);
  static void VKAPI_CALL release(void* self, void* memory);

  VkAllocationCallbacks callbacks_{};
  mutable std::mutex mutex_;
  std::unordered_map<void*, size_t> live_;
  uint64_t liveBytes_ = 0, total_ = 0;
};

}  // namespace prism::test
