// FrameGraph::compile: validate against the device, cull, derive usage and lifetimes,
// place transient memory, plan barriers.
#include <algorithm>

#include "graph/barrier_planner.hpp"
#include "graph/graph_state.hpp"
#include "graph/memory_placement.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

using detail::GraphState;

std::string joinErrors(const std::vector<std::string>& errors) {
  std::string message =
      std::to_string(errors.size()) + " frame graph error" + (errors.size() == 1 ? "" : "s") + ":";
  for (const std::string& error : errors) message += "\n  " + error;
  return message;
}

// Reference-counting from the outputs the world can see: a pass survives if it has side
// effects or writes a version a surviving pass needs, or the final version of an
// imported or persistent resource. A write needs the version it builds on (it may
// change only some subresources).
std::vector<char> findLivePasses(const GraphState& graph) {
  std::vector<char> needed(graph.nodes.size(), 0);
  for (const detail::ResourceRecord& resource : graph.resources) {
    if (resource.kind != ResourceKind::Transient) needed[resource.latestNode] = 1;
  }
  std::vector<char> live(graph.passes.size(), 0);
  for (size_t p = graph.passes.size(); p-- > 0;) {
    const detail::PassRecord& pass = graph.passes[p];
    bool alive = pass.sideEffect;
    for (uint32_t a = pass.firstAccess; !alive && a < pass.firstAccess + pass.accessCount; ++a) {
      const uint32_t output = graph.accesses[a].output;
      alive = output != kInvalidIndex && needed[output];
    }
    if (!alive) continue;
    live[p] = 1;
    for (uint32_t a = pass.firstAccess; a < pass.firstAccess + pass.accessCount; ++a) {
      needed[graph.accesses[a].input] = 1;
    }
  }
  return live;
}

class FormatFeatureCache {
 public:
  explicit FormatFeatureCache(const GraphDevice& device) : device_(device) {}
  VkFormatFeatureFlags features(VkFormat format) {
    for (const auto& [known, flags] : cache_) {
      if (known == format) return flags;
    }
    cache_.emplace_back(format, device_.formatFeatures(format));
    return cache_.back().second;
  }

 private:
  const GraphDevice& device_;
  std::vector<std::pair<VkFormat, VkFormatFeatureFlags>> cache_;
};

std::string usageProblem(const detail::ResourceRecord& resource, const AccessInfo& info,
                         FormatFeatureCache& formats) {
  if (resource.texture) {
    const VkFormatFeatureFlags features = formats.features(resource.textureDesc.format);
    if ((features & info.formatFeature) != info.formatFeature) {
      return std::string(info.name) + " is not supported by format " +
             std::to_string(resource.textureDesc.format) + " (optimal tiling)";
    }
    if (resource.kind == ResourceKind::Imported &&
        (resource.importedTexture.usage & info.imageUsage) != info.imageUsage) {
      return std::string(info.name) + " needs image usage the imported image was not created with";
    }
  } else if (resource.kind == ResourceKind::Imported &&
             (resource.importedBuffer.usage & info.bufferUsage) != info.bufferUsage) {
    return std::string(info.name) + " needs buffer usage the imported buffer was not created with";
  }
  return {};
}

}  // namespace

Status FrameGraph::compile(const GraphDevice& device) {
  GraphState& graph = *state_;
  graph.compiledOk = false;
  CompiledGraph& plan = graph.compiled;
  plan.passes.clear();
  plan.culledPasses.clear();
  plan.imageBarriers.clear();
  plan.bufferBarriers.clear();
  plan.attachments.clear();
  plan.heaps.clear();
  plan.exit = {};
  plan.peakTransientBytes = 0;
  plan.unaliasedTransientBytes = 0;
  plan.resources.assign(graph.resources.size(), ResourcePlan{});
  if (!graph.errors.empty()) return Error{joinErrors(graph.errors)};

  const std::vector<char> live = findLivePasses(graph);
  for (uint32_t p = 0; p < graph.passes.size(); ++p) {
    if (live[p]) {
      PassPlan pass;
      pass.pass = p;
      pass.viewMask = graph.passes[p].viewMask;
      plan.passes.push_back(pass);
    } else {
      plan.culledPasses.push_back(p);
    }
  }

  // Usage and lifetimes from the surviving passes; device support checked per access.
  FormatFeatureCache formats(device);
  std::vector<std::string> errors;
  for (uint32_t r = 0; r < graph.resources.size(); ++r) {
    plan.resources[r].kind = graph.resources[r].kind;
    plan.resources[r].texture = graph.resources[r].texture;
  }
  for (uint32_t order = 0; order < plan.passes.size(); ++order) {
    const detail::PassRecord& pass = graph.passes[plan.passes[order].pass];
    for (uint32_t a = pass.firstAccess; a < pass.firstAccess + pass.accessCount; ++a) {
      const detail::AccessRecord& access = graph.accesses[a];
      const detail::ResourceRecord& resource = graph.resources[access.resource];
      const AccessInfo& info = accessInfo(access.access);
      ResourcePlan& resourcePlan = plan.resources[access.resource];
      if (resourcePlan.culled) resourcePlan.firstPass = order;
      resourcePlan.culled = false;
      resourcePlan.lastPass = order;
      resourcePlan.imageUsage |= info.imageUsage;
      resourcePlan.bufferUsage |= info.bufferUsage;
      if (const std::string problem = usageProblem(resource, info, formats); !problem.empty()) {
        errors.push_back("pass '" + pass.name + "', resource '" + resource.name + "' (" +
                         detail::formatLocation(access.at) + "): " + problem);
      }
    }
  }
  // Imported images must be left in a layout a host can use next.
  for (uint32_t r = 0; r < graph.resources.size(); ++r) {
    const detail::ResourceRecord& resource = graph.resources[r];
    if (resource.kind != ResourceKind::Imported || !resource.texture || !resource.importedTexture.hasExit)
      continue;
    const VkImageLayout exit = resource.importedTexture.exit.layout;
    if (exit != VK_IMAGE_LAYOUT_UNDEFINED && exit != VK_IMAGE_LAYOUT_PREINITIALIZED) continue;
    const ResourcePlan& resourcePlan = plan.resources[r];
    const std::string last =
        resourcePlan.culled
            ? std::string("no pass uses it")
            : "its last pass is '" + graph.passes[plan.passes[resourcePlan.lastPass].pass].name + "'";
    errors.push_back("resource '" + resource.name + "' (imported at " +
                     detail::formatLocation(resource.declaredAt) + "): exit layout " +
                     (exit == VK_IMAGE_LAYOUT_UNDEFINED ? "UNDEFINED" : "PREINITIALIZED") +
                     " is not a layout an image can be left in (" + last +
                     "); give the layout the host uses it in next, or no exit");
  }
  if (!errors.empty()) return Error{joinErrors(errors)};

  // Memory for the transients that survived.
  std::vector<detail::PlacementRequest> requests;
  std::vector<uint32_t> transients;
  for (uint32_t r = 0; r < graph.resources.size(); ++r) {
    const detail::ResourceRecord& resource = graph.resources[r];
    const ResourcePlan& resourcePlan = plan.resources[r];
    if (resource.kind != ResourceKind::Transient || resourcePlan.culled) continue;
    const VkMemoryRequirements requirements =
        resource.texture ? device.imageRequirements(resource.textureDesc, resourcePlan.imageUsage)
                         : device.bufferRequirements(resource.bufferDesc, resourcePlan.bufferUsage);
    requests.push_back({r, requirements, resource.texture});
    transients.push_back(r);
  }
  const detail::PlacementResult aliasing = detail::placeMemory(requests, plan);

  if (Status planned = detail::planBarriers(graph, device, transients, aliasing, plan); !planned)
    return planned;
  graph.compiledOk = true;
  return {};
}

}  // namespace prism::graph
