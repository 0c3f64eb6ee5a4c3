// Derives synchronization2 barriers per subresource (mip x layer) from the declared
// accesses of the surviving passes, merges them into blocks per pass, and adds the
// exit transitions of imported and persistent resources.
//
// Hazards, per subresource:
// - layout change, write after write, write after read: a barrier from the last write
//   (and every read since) to this access;
// - read after write: a barrier unless an earlier barrier already made the write
//   visible to this stage and access;
// - read after read in the same layout: nothing.
// A transient's first use starts from UNDEFINED (its content is discarded) and waits
// for the last use of whatever occupied its memory before (aliasing).
#pragma once

#include "graph/graph_state.hpp"
#include "graph/memory_placement.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph::detail {

// The state persistent textures rest in between frames.
inline constexpr ResourceState kPersistentRestState{
    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

// `aliasing` maps each entry of `transients` (resource indices) to its predecessors.
Status planBarriers(const GraphState& graph, const GraphDevice& device,
                    const std::vector<uint32_t>& transients, const PlacementResult& aliasing,
                    CompiledGraph& plan);

}  // namespace prism::graph::detail
