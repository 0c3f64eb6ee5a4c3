// First-fit sub-allocation of [0, capacity) with alignment and coalescing of freed
// neighbours. Pure bookkeeping (no Vulkan), so it is unit-tested without a GPU.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

namespace prism::vk {

class RangeAllocator {
 public:
  explicit RangeAllocator(uint64_t capacity);

  // Returns the offset of `size` bytes aligned to `alignment` (a power of two).
  std::optional<uint64_t> allocate(uint64_t size, uint64_t alignment);
  // Returns a range given by allocate (offset and the same size).
  void free(uint64_t offset, uint64_t size);

  uint64_t capacity() const { return capacity_; }
  uint64_t bytesInUse() const { return inUse_; }
  size_t freeRangeCount() const { return free_.size(); }

 private:
  uint64_t capacity_;
  uint64_t inUse_ = 0;
  std::map<uint64_t, uint64_t> free_;  // offset -> size, never adjacent
};

}  // namespace prism::vk
