// The frame-graph panel: every pass of the last compiled frame in execution order with its
// GPU time (timestamp queries, smoothed) and barriers, the culled passes, each transient's
// lifetime as a bar over the pass list (bars sharing a heap range alias), and the
// transient memory with and without aliasing.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "prism/graph/frame_graph.hpp"
#include "prism/graph/graph_resources.hpp"

// What the panel shows of a compiled graph, copied (the graph is rebuilt each frame).
struct GraphSnapshot {
  struct Pass {
    std::string name;
    uint32_t imageBarriers = 0, bufferBarriers = 0;
  };
  struct Transient {
    std::string name;
    uint32_t firstPass = 0, lastPass = 0;  // into passes
    uint32_t heap = 0;
    VkDeviceSize offset = 0, size = 0;
  };
  std::vector<Pass> passes;  // executed, in order
  std::vector<std::string> culled;
  std::vector<Transient> transients;
  VkDeviceSize peakTransientBytes = 0, unaliasedTransientBytes = 0;

  static GraphSnapshot of(const prism::graph::FrameGraph& graph);
};

// GPU time per pass name, smoothed over frames (an exponential mean).
class PassTimes {
 public:
  void add(std::span<const prism::graph::PassTiming> timings);
  double milliseconds(const std::string& pass) const;  // < 0: never timed
  double total() const { return total_; }

 private:
  std::map<std::string, double> smoothed_;
  double total_ = 0.0;
};

// With `deterministic`, the times (clock-bound) are not shown, so screenshots repeat.
void drawGraphPanel(const GraphSnapshot& graph, const PassTimes& times, bool deterministic, bool* open);
