// Filtered importance sampling at a range of sample counts versus plain importance
// sampling at 1,024 samples: GPU time per level (timestamp queries) and RMS relative
// error against the brute-force integral, on the two environments of the specular
// tests, at a bake-sized cube. Prints markdown tables for BENCHMARKS.md.
//
// Usage: prism_specular_bench [size=128] [probes=200]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "math/ggx.hpp"
#include "passes/specular_prefilter.hpp"
#include "prism/graph/frame_graph.hpp"
#include "specular_study.hpp"

namespace {

using namespace prism;

struct Config {
  uint32_t samples;
  bool filtered;
};

int run(uint32_t size, int probes) {
  auto context = Context::createHeadless();
  if (!context.ok()) {
    std::fprintf(stderr, "prism_specular_bench: %s\n", context.error().message.c_str());
    return 1;
  }
  const uint32_t levels = graph::TextureDesc::fullMipCount(size);
  const std::vector<Config> configs = {{1024, false}, {16, true}, {32, true},  {64, true},
                                       {128, true},   {256, true}, {1024, true}};
  struct Environment {
    const char* name;
    CubeRgba32f cube;
  };
  const Environment environments[] = {{"sky with a bright sun", test::skyWithSun(size)},
                                      {"high-frequency checker", test::highFrequencyChecker(size)},
                                      {"sky with a tiny 2,000x sun (stress)", test::skyWithTinySun(size)}};
  std::printf("%u cube, %u levels, %d probes per level, device %s\n\n", size, levels, probes,
              context->deviceInfo().name.c_str());
  for (const Environment& environment : environments) {
    std::printf("### %s\n\n| method | GPU ms (all levels) |", environment.name);
    for (uint32_t level = 1; level < levels; ++level) {
      std::printf(" level %u (r %.2f) |", level, math::roughnessForMip(level, levels));
    }
    std::printf("\n|---|---|");
    for (uint32_t level = 1; level < levels; ++level) std::printf("---|");
    std::printf("\n");
    for (const Config& config : configs) {
      auto chain = test::runSpecularChain(*context, environment.cube, levels, config.samples, config.filtered);
      if (!chain.ok()) {
        std::fprintf(stderr, "prism_specular_bench: %s\n", chain.error().message.c_str());
        return 1;
      }
      auto rms = test::levelErrors(context->state(), environment.cube, chain->chain, levels, probes);
      if (!rms.ok()) {
        std::fprintf(stderr, "prism_specular_bench: %s\n", rms.error().message.c_str());
        return 1;
      }
      std::printf("| %s %u | %.1f |", config.filtered ? "FIS" : "plain IS", config.samples, chain->totalGpuMs);
      for (uint32_t level = 1; level < levels; ++level) std::printf(" %.2f%% |", (*rms)[level] * 100.0);
      std::printf("\n");
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const uint32_t size = argc > 1 ? uint32_t(std::strtoul(argv[1], nullptr, 10)) : 128;
  const int probes = argc > 2 ? std::atoi(argv[2]) : 200;
  if (size < 8 || size > 1024 || probes < 1) {
    std::fprintf(stderr, "usage: prism_specular_bench [size 8..1024] [probes >= 1]\n");
    return 2;
  }
  return run(size, probes);
}
