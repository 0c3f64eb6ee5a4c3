#include "vk/range_allocator.hpp"

#include <cassert>

namespace prism::vk {

RangeAllocator::RangeAllocator(uint64_t capacity) : capacity_(capacity) {
  if (capacity > 0) free_.emplace(0, capacity);
}

std::optional<uint64_t> RangeAllocator::allocate(uint64_t size, uint64_t alignment) {
  assert(alignment != 0 && (alignment & (alignment - 1)) == 0);
  if (size == 0) return std::nullopt;
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    const auto [start, length] = *it;
    const uint64_t aligned = (start + alignment - 1) & ~(alignment - 1);
    const uint64_t padding = aligned - start;
    if (padding > length || length - padding < size) continue;

    // Split the free range into the padding before and the remainder after.
    free_.erase(it);
    if (padding > 0) free_.emplace(start, padding);
    const uint64_t tail = length - padding - size;
    if (tail > 0) free_.emplace(aligned + size, tail);
    inUse_ += size;
    return aligned;
  }
  return std::nullopt;
}

void RangeAllocator::free(uint64_t offset, uint64_t size) {
  assert(offset + size <= capacity_ && size <= inUse_);
  inUse_ -= size;
  auto [it, inserted] = free_.emplace(offset, size);
  assert(inserted);
  // Merge with the following range, then with the preceding one.
  auto next = std::next(it);
  if (next != free_.end() && it->first + it->second == next->first) {
    it->second += next->second;
    free_.erase(next);
  }
  if (it != free_.begin()) {
    auto previous = std::prev(it);
    if (previous->first + previous->second == it->first) {
      previous->second += it->second;
      free_.erase(it);
    }
  }
}

}  // namespace prism::vk
