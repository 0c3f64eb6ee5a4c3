#include "passes/radiance_store.hpp"

namespace prism::passes {

RadianceStore addRadianceStore(const vk::ContextState& state, graph::FrameGraph& graph,
                               const std::string& name, const ibl::CubeStorage& storage, graph::Buffer buffer,
                               const std::string& problem) {
  if (!buffer.valid()) buffer = graph.create(name + ".store", graph::BufferDesc{kRadianceStoreBytes});
  struct Set {
    graph::Buffer store;
  };
  const RadianceStoreData data{0, storage.scale, storage.largest(), 0};
  const graph::Buffer written =
      graph
          .addPass<Set>(
              name + ".store",
              [&](graph::Builder& b, Set& d) {
                const std::string why = problem.empty() ? storage.problem() : problem;
                if (!why.empty()) b.fail(name + ": " + why);
                d.store = b.write(buffer, graph::Access::TransferDst);
              },
              [vk = &state.vk, data](const Set& d, graph::PassContext& pass) {
                vk->vkCmdUpdateBuffer(pass.commands(), pass.buffer(d.store), 0, sizeof data, &data);
              })
          .store;
  return {written, storage};
}

}  // namespace prism::passes
