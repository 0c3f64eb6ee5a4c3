#include "graph_panel.hpp"

#include <imgui.h>

#include <algorithm>

namespace {
constexpr double kSmoothing = 0.1;  // each frame's weight in the mean

ImU32 heapColor(uint32_t heap) {
  static constexpr ImU32 kColors[] = {IM_COL32(90, 160, 230, 255), IM_COL32(230, 150, 70, 255),
                                      IM_COL32(120, 200, 120, 255), IM_COL32(200, 110, 200, 255)};
  return kColors[heap % 4];
}

double mebibytes(VkDeviceSize bytes) { return double(bytes) / double(1 << 20); }
}  // namespace

GraphSnapshot GraphSnapshot::of(const prism::graph::FrameGraph& graph) {
  const prism::graph::CompiledGraph& compiled = graph.compiled();
  GraphSnapshot snapshot;
  for (const prism::graph::PassPlan& pass : compiled.passes) {
    snapshot.passes.push_back(
        {std::string(graph.passName(pass.pass)), pass.imageBarriers.count, pass.bufferBarriers.count});
  }
  for (const uint32_t pass : compiled.culledPasses) snapshot.culled.emplace_back(graph.passName(pass));
  for (uint32_t r = 0; r < compiled.resources.size(); ++r) {
    const prism::graph::ResourcePlan& plan = compiled.resources[r];
    if (plan.kind != prism::graph::ResourceKind::Transient || plan.culled) continue;
    snapshot.transients.push_back({std::string(graph.resourceName(r)), plan.firstPass, plan.lastPass, plan.heap,
                                   plan.offset, plan.size});
  }
  snapshot.peakTransientBytes = compiled.peakTransientBytes;
  snapshot.unaliasedTransientBytes = compiled.unaliasedTransientBytes;
  return snapshot;
}

void PassTimes::add(std::span<const prism::graph::PassTiming> timings) {
  if (timings.empty()) return;
  double total = 0.0;
  for (const prism::graph::PassTiming& timing : timings) {
    auto [entry, fresh] = smoothed_.try_emplace(timing.pass, timing.milliseconds);
    if (!fresh) entry->second += kSmoothing * (timing.milliseconds - entry->second);
    total += timing.milliseconds;
  }
  total_ = total_ == 0.0 ? total : total_ + kSmoothing * (total - total_);
}

double PassTimes::milliseconds(const std::string& pass) const {
  const auto found = smoothed_.find(pass);
  return found == smoothed_.end() ? -1.0 : found->second;
}

void drawGraphPanel(const GraphSnapshot& graph, const PassTimes& times, bool deterministic, bool* open) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(560.0f, 0.5f * display.x), std::min(440.0f, 0.6f * display.y)),
                           ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Frame graph", open)) {
    ImGui::End();
    return;
  }
  ImGui::Text("%zu passes, %zu culled; transients %.1f MiB aliased (%.1f MiB without)", graph.passes.size(),
              graph.culled.size(), mebibytes(graph.peakTransientBytes), mebibytes(graph.unaliasedTransientBytes));
  if (deterministic) {
    ImGui::TextDisabled("GPU times hidden (--deterministic)");
  } else {
    ImGui::Text("GPU %.2f ms a frame (smoothed)", times.total());
  }
  if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit,
                        ImVec2(0, 170))) {
    ImGui::TableSetupColumn("pass", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("GPU ms");
    ImGui::TableSetupColumn("barriers");
    ImGui::TableHeadersRow();
    for (const GraphSnapshot::Pass& pass : graph.passes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(pass.name.c_str());
      ImGui::TableNextColumn();
      const double ms = times.milliseconds(pass.name);
      if (deterministic || ms < 0.0) {
        ImGui::TextDisabled("-");
      } else {
        ImGui::Text("%.3f", ms);
      }
      ImGui::TableNextColumn();
      ImGui::Text("%u + %u", pass.imageBarriers, pass.bufferBarriers);
    }
    for (const std::string& pass : graph.culled) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s (culled)", pass.c_str());
    }
    ImGui::EndTable();
  }
  // Lifetimes: a row per transient, its bar from its first to its last pass; the colour is
  // its heap, and the label its range in it, so overlapping ranges of one heap in disjoint
  // lifetimes are the aliasing.
  ImGui::TextUnformatted("Transient lifetimes over the passes (colour: heap; [offset, size] in MiB)");
  if (ImGui::BeginChild("lifetimes", ImVec2(0, 0), true)) {
    const float labelWidth = 260.0f;
    const float width = std::max(60.0f, ImGui::GetContentRegionAvail().x - labelWidth);
    const float passWidth = width / float(std::max<size_t>(1, graph.passes.size()));
    ImDrawList* draw = ImGui::GetWindowDrawList();
    for (const GraphSnapshot::Transient& transient : graph.transients) {
      ImGui::Text("%s h%u [%.2f, %.2f]", transient.name.c_str(), transient.heap, mebibytes(transient.offset),
                  mebibytes(transient.size));
      ImGui::SameLine(labelWidth);
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const float x0 = at.x + passWidth * float(transient.firstPass);
      const float x1 = at.x + passWidth * float(transient.lastPass + 1);
      draw->AddRectFilled(ImVec2(x0, at.y + 2), ImVec2(x1, at.y + ImGui::GetTextLineHeight()),
                          heapColor(transient.heap));
      ImGui::Dummy(ImVec2(width, ImGui::GetTextLineHeight()));
    }
  }
  ImGui::EndChild();
  ImGui::End();
}
