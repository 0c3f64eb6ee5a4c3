// Runs a compiled graph in one command buffer of Prism's own (headless contexts only,
// see vk::submitOneShot) and waits: for tools and tests, not for a host's frame loop.
#pragma once

#include <string_view>

#include "prism/graph/frame_graph.hpp"
#include "prism/graph/graph_resources.hpp"
#include "vk/context_state.hpp"

namespace prism::graph {

// The first error of recording (FrameGraph::execute) or of the submission.
Status executeOneShot(vk::ContextState& state, FrameGraph& graph, GraphResources& resources,
                      std::string_view label);

}  // namespace prism::graph
