// Time-sliced updates of many runtime probes under one GPU budget a frame (the planning
// half of runtime probes: which work items run this frame; the passes that run them
// record what it returns).
//
// A probe's update is a cycle of work items in order: its six capture faces, the mip
// chain, each prefiltered level, the irradiance. Each frame, plan() spends at most the
// host's budget (GPU milliseconds, by the cost model) across every probe that needs
// work, most urgent first: urgency is priority x (1 + frames waited), so a long-waiting
// low-priority probe is served in the end. The one exception to the budget: when its
// first item alone exceeds it, a frame plans that item alone (every cycle ends). Once a
// probe's next item does not fit, what is left of the budget goes only to cycles under way.
//
// Each probe has two versions (slots). A cycle writes the one not live; the frame after
// its last item was planned (recorded), that version goes live and the probe's
// generation counts up. Shading reads liveSlot(), so no frame sees a half-updated probe.
// A cycle's first item says so (startsCycle): snapshot the scene for the whole cycle
// there. Marking a probe dirty during its cycle queues one more cycle; it never restarts
// the running one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace prism::ibl {

enum class ProbeWork : uint8_t { CaptureFace, MipChain, PrefilterLevel, Irradiance };
inline constexpr uint32_t kProbeWorkKinds = 4;

struct ProbeWorkItem {
  uint32_t probe = 0;
  ProbeWork kind = ProbeWork::CaptureFace;
  uint32_t index = 0;           // the face (CaptureFace) or the level, from 1 (PrefilterLevel)
  uint32_t slot = 0;            // the version it writes: never the live one
  bool startsCycle = false;     // snapshot the scene state for this cycle here
  bool completesCycle = false;  // the version goes live from the next frame
};

enum class ProbeUpdate : uint8_t {
  Once,         // one version, then only when marked dirty
  OnDemand,     // a first version, then only when marked dirty
  EveryNFrames  // a new cycle starts every `everyFrames` frames (or as soon as one ends)
};

struct ProbeSchedule {
  float priority = 1.0f;  // > 0
  ProbeUpdate update = ProbeUpdate::Once;
  uint32_t everyFrames = 1;
};

// The work items of one cycle.
struct ProbeCycleShape {
  uint32_t faces = 6;
  uint32_t prefilterLevels = 8;  // levels 1..prefilterLevels
  bool irradiance = true;
  uint32_t items() const { return faces + 1 + prefilterLevels + (irradiance ? 1 : 0); }
};

enum class ProbeState : uint8_t {
  Stale,     // no version yet
  Live,      // its version is current
  Waiting,   // live (or stale) and due for a new cycle
  Updating,  // a cycle is under way; shading reads the previous version
};

class ProbeScheduler {
 public:
  explicit ProbeScheduler(ProbeCycleShape shape = {});

  uint32_t addProbe(const ProbeSchedule& schedule);  // due at once: it needs a first version
  // A probe whose one version (slot 0, generation 1) comes from elsewhere (a bake): never
  // planned; markDirty and updateNow leave it alone.
  uint32_t addStaticProbe();
  uint32_t probeCount() const { return uint32_t(probes_.size()); }
  void markDirty(uint32_t probe);
  // The next plan() runs this probe's whole cycle (from where it is), budget or not:
  // loading screens, teleports.
  void updateNow(uint32_t probe);

  // The work of frame `frame` (frames count up by one), in recording order.
  std::vector<ProbeWorkItem> plan(uint64_t frame, double budgetMs);

  // The cost model: each item's GPU time, set per kind (until measured) or measured
  // (timestamp queries of the items that ran: the median of the last kCostSamples, so one
  // outlier, such as a driver compiling a shader on first use, does not skew the plan for
  // long). Faces share one cost; each prefiltered level has its own (they differ by 10x).
  static constexpr uint32_t kCostSamples = 8;
  void setCost(ProbeWork kind, double milliseconds);
  void measured(const ProbeWorkItem& item, double milliseconds);
  double cost(const ProbeWorkItem& item) const { return costs_[costSlot(item)].milliseconds; }

  uint32_t liveSlot(uint32_t probe) const { return probes_[probe].live; }
  uint64_t generation(uint32_t probe) const { return probes_[probe].generation; }
  ProbeState state(uint32_t probe) const;
  // The frame whose scene state the probe's running (or last) cycle shows.
  uint64_t snapshotFrame(uint32_t probe) const { return probes_[probe].snapshot; }

 private:
  struct Probe {
    ProbeSchedule schedule;
    uint32_t live = 0;
    uint64_t generation = 0;
    bool due = true, again = false, now = false;
    uint32_t next = 0;  // the next item of the cycle; 0: none under way
    uint64_t dueSince = 0, cycleStart = 0, snapshot = 0;
    bool completing = false;  // the last item was planned: goes live at the next plan
    bool started = false;     // a cycle ever started (EveryNFrames timing)
    bool fixed = false;       // a static probe
  };
  ProbeWorkItem item(uint32_t probe, uint32_t step) const;
  // Where an item's cost is kept: faces, mip chain, irradiance, then one per level.
  std::size_t costSlot(const ProbeWorkItem& item) const;
  void settle(uint64_t frame);  // completions and due cycles, at the start of a frame

  ProbeCycleShape shape_;
  std::vector<Probe> probes_;
  uint64_t frame_ = 0;  // of the last plan
  struct Cost {
    double milliseconds = 1.0;        // the estimate
    std::vector<double> samples;      // the last kCostSamples measurements, oldest first
  };
  std::vector<Cost> costs_;
};

}  // namespace prism::ibl
