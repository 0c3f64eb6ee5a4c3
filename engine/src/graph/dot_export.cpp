// FrameGraph::toDot: passes as boxes, resource versions as ellipses, culled nodes grey,
// and on each edge into a pass the barriers planned for it.
#include <sstream>

#include "graph/graph_state.hpp"

namespace prism::graph {
namespace {

const char* layoutName(VkImageLayout layout) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED:
      return "UNDEFINED";
    case VK_IMAGE_LAYOUT_GENERAL:
      return "GENERAL";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
      return "COLOR_ATTACHMENT";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
      return "DEPTH_ATTACHMENT";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL:
      return "DEPTH_READ_ONLY";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
      return "SHADER_READ_ONLY";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
      return "TRANSFER_SRC";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
      return "TRANSFER_DST";
    default:
      return "OTHER";
  }
}

std::string escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string FrameGraph::toDot() const {
  const detail::GraphState& graph = *state_;
  const CompiledGraph& plan = graph.compiled;
  std::vector<char> live(graph.passes.size(), 0);
  std::vector<const PassPlan*> planOf(graph.passes.size(), nullptr);
  for (const PassPlan& pass : plan.passes) {
    live[pass.pass] = 1;
    planOf[pass.pass] = &pass;
  }

  std::ostringstream dot;
  dot << "digraph frame_graph {\n  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=8];\n";
  for (uint32_t p = 0; p < graph.passes.size(); ++p) {
    dot << "  pass" << p << " [shape=box, style=\"rounded,filled\", label=\"" << escaped(graph.passes[p].name)
        << "\", fillcolor=\"" << (live[p] ? "#ffd27f" : "#dddddd") << "\""
        << (live[p] ? "" : ", fontcolor=\"#888888\"") << "];\n";
  }
  // Version 0 of a transient is "not yet written": the first writer creates it.
  auto shown = [&](uint32_t n) {
    return graph.nodes[n].version > 0 ||
           graph.resources[graph.nodes[n].resource].kind != ResourceKind::Transient;
  };
  for (uint32_t n = 0; n < graph.nodes.size(); ++n) {
    if (!shown(n)) continue;
    const detail::VersionNode& node = graph.nodes[n];
    const bool culled = plan.resources.empty() || plan.resources[node.resource].culled;
    const detail::ResourceRecord& resource = graph.resources[node.resource];
    const char* fill = culled                                      ? "#dddddd"
                       : resource.kind == ResourceKind::Imported   ? "#9fd3a8"
                       : resource.kind == ResourceKind::Persistent ? "#b7c7f0"
                                                                   : "#e8f1fb";
    dot << "  node" << n << " [shape=ellipse, style=filled, fillcolor=\"" << fill << "\", label=\""
        << escaped(resource.name) << " v" << node.version << "\"" << (culled ? ", fontcolor=\"#888888\"" : "")
        << "];\n";
  }
  for (uint32_t p = 0; p < graph.passes.size(); ++p) {
    const detail::PassRecord& pass = graph.passes[p];
    for (uint32_t a = pass.firstAccess; a < pass.firstAccess + pass.accessCount; ++a) {
      const detail::AccessRecord& access = graph.accesses[a];
      const char* color = live[p] ? "#333333" : "#bbbbbb";
      // Each edge carries the barriers planned before the pass for its subresources.
      std::string label = accessInfo(access.access).name;
      if (const PassPlan* passPlan = planOf[p]) {
        for (uint32_t i = 0; i < passPlan->imageBarriers.count; ++i) {
          const ImageBarrierPlan& b = plan.imageBarriers[passPlan->imageBarriers.first + i];
          const Subresource& r = access.range;
          const bool overlaps = b.resource == access.resource && b.baseMip < r.baseMip + r.mipCount &&
                                r.baseMip < b.baseMip + b.mipCount &&
                                b.baseLayer < r.baseLayer + r.layerCount &&
                                r.baseLayer < b.baseLayer + b.layerCount;
          if (!overlaps) continue;
          label += std::string("\\n") + layoutName(b.oldLayout) + " -> " + layoutName(b.newLayout) +
                   " (mip " + std::to_string(b.baseMip) + "+" + std::to_string(b.mipCount) + ")";
        }
      }
      if (access.output != kInvalidIndex) {
        // A write builds on the version before it (it may change only some subresources).
        if (shown(access.input)) {
          dot << "  node" << access.input << " -> pass" << p << " [style=dashed, color=\"" << color
              << "\"];\n";
        }
        dot << "  pass" << p << " -> node" << access.output;
      } else {
        dot << "  node" << access.input << " -> pass" << p;
      }
      dot << " [color=\"" << color << "\", label=\"" << label << "\"];\n";
    }
  }
  dot << "}\n";
  return dot.str();
}

}  // namespace prism::graph
