// What --stats measures (BENCHMARKS.md): the UI shown and hidden in alternating blocks of
// frames, so the machine's drift lands on both alike and the UI's cost is a ratio within
// one run. The first frames of each block are left out: the pass timings come from a
// frame that completed one or two frames earlier.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

class FrameStats {
 public:
  // Frame `tick` took `wallMs` (the GPU `gpuMs`, the UI pass `uiMs`) with the UI shown or
  // not; returns whether the UI is shown next frame.
  bool record(uint64_t tick, bool uiShown, double wallMs, double gpuMs, double uiMs);
  // One line a half to stderr, for frames of `extent`.
  void print(VkExtent2D extent) const;

 private:
  static constexpr uint64_t kWarmUpFrames = 10, kBlockFrames = 10, kBlockSettle = 3;
  struct Half {
    double wallMs = 0.0, gpuMs = 0.0, uiMs = 0.0;
    uint64_t frames = 0;
  };
  Half shown_, hidden_;
};
