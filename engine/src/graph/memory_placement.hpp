// Places transient resources in heaps so that resources whose lifetimes do not overlap
// share memory. Linear scan in order of first use: a resource takes the first free,
// aligned range, and its range is freed after its last use.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "prism/graph/plan.hpp"

namespace prism::graph::detail {

struct PlacementRequest {
  uint32_t resource;  // index into CompiledGraph::resources
  VkMemoryRequirements requirements;
  bool image;
};

struct PlacementResult {
  // For each request (same order): the resources that last occupied any of its bytes;
  // its first use must wait for their last use (the aliasing barrier).
  std::vector<Span> predecessorSpans;
  std::vector<uint32_t> predecessors;
};

// Fills heap/offset/size of each requested resource in `plan.resources`, and plan.heaps,
// peakTransientBytes and unaliasedTransientBytes.
PlacementResult placeMemory(const std::vector<PlacementRequest>& requests, CompiledGraph& plan);

}  // namespace prism::graph::detail
