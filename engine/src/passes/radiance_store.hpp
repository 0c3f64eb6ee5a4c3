// The buffer the passes that write a runtime cube read its pre-exposure and clamp from,
// and count the texels they clamped in (shaders/common/radiance_store.glsl).
#pragma once

#include <cstdint>
#include <string>

#include "prism/graph/frame_graph.hpp"
#include "prism/ibl/cube_storage.hpp"
#include "vk/context_state.hpp"

namespace prism::passes {

struct RadianceStoreData {
  uint32_t clampedTexels = 0;
  float scale = 1.0f;
  float largest = 0.0f;
  uint32_t unused = 0;
};
inline constexpr VkDeviceSize kRadianceStoreBytes = sizeof(RadianceStoreData);

// What a cube writer is given: the buffer (each writer writes its next version) and the
// storage it was set for.
struct RadianceStore {
  graph::Buffer buffer;
  ibl::CubeStorage storage;
};

// Pass "<name>.store": `buffer` (a new transient buffer when invalid) set for writes of
// `storage`, its count 0. The pass fails on `problem`, or when the storage cannot be used.
RadianceStore addRadianceStore(const vk::ContextState& state, graph::FrameGraph& graph,
                               const std::string& name, const ibl::CubeStorage& storage,
                               graph::Buffer buffer = {}, const std::string& problem = {});

}  // namespace prism::passes
