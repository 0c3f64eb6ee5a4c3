#include "graph/execute_one_shot.hpp"

#include "prism/try.hpp"
#include "vk/commands.hpp"

namespace prism::graph {

Status executeOneShot(vk::ContextState& state, FrameGraph& graph, GraphResources& resources,
                      std::string_view label) {
  Status executed;
  PRISM_TRY(vk::submitOneShot(
      state, label, [&](VkCommandBuffer commands) { executed = graph.execute(resources, commands); }));
  return executed;
}

}  // namespace prism::graph
