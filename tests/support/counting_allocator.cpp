#include "counting_allocator.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace prism::test {

CountingAllocator::CountingAllocator() {
  callbacks_.pUserData = this;
  callbacks_.pfnAllocation = &CountingAllocator::allocate;
  callbacks_.pfnReallocation = &CountingAllocator::reallocate;
  callbacks_.pfnFree = &CountingAllocator::release;
}

size_t CountingAllocator::liveAllocations() const {
  std::lock_guard lock(mutex_);
  return live_.size();
}

uint64_t CountingAllocator::liveBytes() const {
  std::lock_guard lock(mutex_);
  return liveBytes_;
}

uint64_t CountingAllocator::totalAllocations() const {
  std::lock_guard lock(mutex_);
  return total_;
}

void* CountingAllocator::allocate(void* self, size_t size, size_t alignment, VkSystemAllocationScope) {
  // Drivers may ask for 0 bytes (lavapipe records empty command payloads so) and take a
  // null answer as out of memory: they get a real, minimal block.
  void* memory = nullptr;
  if (posix_memalign(&memory, std::max(alignment, sizeof(void*)), std::max<size_t>(size, 1)) != 0)
    return nullptr;
  auto& counter = *static_cast<CountingAllocator*>(self);
  std::lock_guard lock(counter.mutex_);
  counter.live_[memory] = size;
  counter.liveBytes_ += size;
  counter.total_++;
  return memory;
}

void* CountingAllocator::reallocate(void* self, void* original, size_t size, size_t alignment,
                                    VkSystemAllocationScope scope) {
  if (original == nullptr) return allocate(self, size, alignment, scope);
  if (size == 0) {
    release(self, original);
    return nullptr;
  }
  auto& counter = *static_cast<CountingAllocator*>(self);
  size_t oldSize = 0;
  {
    std::lock_guard lock(counter.mutex_);
    oldSize = counter.live_.at(original);
  }
  void* memory = allocate(self, size, alignment, scope);
  if (memory == nullptr) return nullptr;  // the original stays valid, as the spec asks
  std::memcpy(memory, original, std::min(oldSize, size));
  release(self, original);
  return memory;
}

void CountingAllocator::release(void* self, void* memory) {
  if (memory == nullptr) return;
  auto& counter = *static_cast<CountingAllocator*>(self);
  {
    std::lock_guard lock(counter.mutex_);
    const auto it = counter.live_.find(memory);
    if (it == counter.live_.end()) std::abort();  // freeing what these callbacks never made
    counter.liveBytes_ -= it->second;
    counter.live_.erase(it);
  }
  std::free(memory);
}

}  // namespace prism::test
