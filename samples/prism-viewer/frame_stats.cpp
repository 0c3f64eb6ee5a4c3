#include "frame_stats.hpp"

#include <cstdio>
#include <initializer_list>

bool FrameStats::record(uint64_t tick, bool uiShown, double wallMs, double gpuMs, double uiMs) {
  Half& measured = uiShown ? shown_ : hidden_;
  if (tick > kWarmUpFrames && tick % kBlockFrames >= kBlockSettle) {
    measured.wallMs += wallMs;
    measured.gpuMs += gpuMs;
    measured.uiMs += uiMs;
    ++measured.frames;
  }
  return tick % kBlockFrames == 0 ? !uiShown : uiShown;
}

void FrameStats::print(VkExtent2D extent) const {
  for (const Half* h : {&shown_, &hidden_}) {
    if (h->frames == 0) continue;
    const double n = double(h->frames);
    std::fprintf(stderr,
                 "prism-viewer: stats: UI %s, %llu frames at %ux%u: %.2f ms a frame (wall), %.2f ms GPU, of it "
                 "the UI pass %.3f ms\n",
                 h == &shown_ ? "on" : "off", (unsigned long long)h->frames, extent.width, extent.height,
                 h->wallMs / n, h->gpuMs / n, h->uiMs / n);
  }
}
