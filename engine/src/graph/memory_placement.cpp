#include "graph/memory_placement.hpp"

#include <algorithm>
#include <map>
#include <queue>

#include "vk/range_allocator.hpp"

namespace prism::graph::detail {
namespace {

constexpr uint64_t kUnbounded = uint64_t(1) << 62;  // heaps grow to their high-water mark

struct HeapBuilder {
  uint32_t memoryTypeBits;
  bool image;
  vk::RangeAllocator ranges{kUnbounded};
  uint64_t highWater = 0;
  uint64_t alignment = 1;
  // Disjoint [offset, end) segments, each tagged with the resource that used it last.
  struct Segment {
    uint64_t end;
    uint32_t resource;
  };
  std::map<uint64_t, Segment> occupants;
};

// Records `resource` as the occupant of [begin, end), collecting the resources it replaces.
void occupy(HeapBuilder& heap, uint64_t begin, uint64_t end, uint32_t resource,
            std::vector<uint32_t>& replaced) {
  auto it = heap.occupants.upper_bound(begin);
  if (it != heap.occupants.begin()) --it;
  while (it != heap.occupants.end() && it->first < end) {
    const uint64_t segmentBegin = it->first;
    const HeapBuilder::Segment segment = it->second;
    if (segment.end <= begin) {
      ++it;
      continue;
    }
    if (std::find(replaced.begin(), replaced.end(), segment.resource) == replaced.end()) {
      replaced.push_back(segment.resource);
    }
    it = heap.occupants.erase(it);
    if (segmentBegin < begin)
      heap.occupants.emplace(segmentBegin, HeapBuilder::Segment{begin, segment.resource});
    if (segment.end > end) heap.occupants.emplace(end, HeapBuilder::Segment{segment.end, segment.resource});
  }
  heap.occupants.emplace(begin, HeapBuilder::Segment{end, resource});
}

}  // namespace

PlacementResult placeMemory(const std::vector<PlacementRequest>& requests, CompiledGraph& plan) {
  PlacementResult result;
  result.predecessorSpans.resize(requests.size());
  std::vector<HeapBuilder> heaps;

  std::vector<uint32_t> order(requests.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const uint32_t firstA = plan.resources[requests[a].resource].firstPass;
    const uint32_t firstB = plan.resources[requests[b].resource].firstPass;
    return firstA != firstB ? firstA < firstB : a < b;
  });

  // Live placements ordered by last use, earliest first.
  using Live = std::pair<uint32_t, uint32_t>;  // (last pass, request)
  std::priority_queue<Live, std::vector<Live>, std::greater<>> live;
  std::vector<uint32_t> heapOf(requests.size());
  std::vector<uint32_t> replaced;
  std::vector<uint64_t> offsetOf(requests.size());

  for (uint32_t request : order) {
    const PlacementRequest& wanted = requests[request];
    ResourcePlan& resource = plan.resources[wanted.resource];
    while (!live.empty() && live.top().first < resource.firstPass) {
      const uint32_t done = live.top().second;
      live.pop();
      heaps[heapOf[done]].ranges.free(offsetOf[done], requests[done].requirements.size);
    }

    uint32_t heapIndex = 0;
    while (heapIndex < heaps.size() &&
           (heaps[heapIndex].memoryTypeBits != wanted.requirements.memoryTypeBits ||
            heaps[heapIndex].image != wanted.image)) {
      ++heapIndex;
    }
    if (heapIndex == heaps.size()) heaps.push_back({wanted.requirements.memoryTypeBits, wanted.image});
    HeapBuilder& heap = heaps[heapIndex];

    const uint64_t size = wanted.requirements.size;
    const uint64_t alignment = std::max<uint64_t>(1, wanted.requirements.alignment);
    const uint64_t offset = *heap.ranges.allocate(size, alignment);  // unbounded: always fits
    heap.highWater = std::max(heap.highWater, offset + size);
    heap.alignment = std::max(heap.alignment, alignment);

    replaced.clear();
    occupy(heap, offset, offset + size, wanted.resource, replaced);
    result.predecessorSpans[request] = {uint32_t(result.predecessors.size()), uint32_t(replaced.size())};
    result.predecessors.insert(result.predecessors.end(), replaced.begin(), replaced.end());

    heapOf[request] = heapIndex;
    offsetOf[request] = offset;
    resource.heap = heapIndex;
    resource.offset = offset;
    resource.size = size;
    plan.unaliasedTransientBytes += size;
    live.push({resource.lastPass, request});
  }

  plan.heaps.clear();
  plan.peakTransientBytes = 0;
  for (const HeapBuilder& heap : heaps) {
    plan.heaps.push_back({heap.highWater, heap.alignment, heap.memoryTypeBits, heap.image});
    plan.peakTransientBytes += heap.highWater;
  }
  return result;
}

}  // namespace prism::graph::detail
