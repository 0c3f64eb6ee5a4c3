// The specular chain's methods against plain importance sampling at 1,024 samples: GPU
// time (timestamp queries, whole chain and per level) and RMS relative error per level
// against the brute-force integral, on the environments of the specular tests and a
// stress case. "FIS, all levels" samples every level; the defaults are the adaptive tile
// quadrature at the smooth levels and the tile sum at the rough ones. Prints markdown
// tables for BENCHMARKS.md.
//
// --photos: the same methods on blender-data's city, courtyard and sunset, each made into
// a cube as prism-bake makes it, judged against a brute force over the photograph's own
// pixels (luminance, 64 random texels a level).
//
// Usage: prism_specular_bench [size=128] [probes=200] | --photos [size=256]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "graph/texture_io.hpp"
#include "math/ggx.hpp"
#include "passes/specular_prefilter.hpp"
#include "photo_reference.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/ibl/probe_set.hpp"
#include "prism/image.hpp"
#include "prism/image/radiance_policy.hpp"
#include "prism/render/probe_bake.hpp"
#include "specular_study.hpp"
#include "vk/context_state.hpp"

namespace {

using namespace prism;

struct Config {
  std::string name;
  passes::SpecularSettings settings;
};

// `samples` at every level; no tiles.
passes::SpecularSettings sampled(uint32_t samples, bool filtered, float tileRoughness = 2.0f) {
  passes::SpecularSettings settings;
  settings.samplesPerLevel = {samples};
  settings.filtered = filtered;
  settings.tileRoughness = tileRoughness;
  return settings;
}

// The smooth levels by FIS with `samples` at level 1 (the default before the quadrature).
passes::SpecularSettings fisAt(uint32_t samples) {
  passes::SpecularSettings settings;
  settings.samples = samples;
  settings.lobeOpening = 0.0f;
  return settings;
}

// A markdown table's title and head: the method, its GPU time, the error per level.
void printErrorTableHead(const char* title, uint32_t levels) {
  std::printf("### %s\n\n| method | GPU ms (all levels) |", title);
  for (uint32_t level = 1; level < levels; ++level) {
    std::printf(" level %u (r %.2f) |", level, math::roughnessForMip(level, levels));
  }
  std::printf("\n|---|---|");
  for (uint32_t level = 1; level < levels; ++level) std::printf("---|");
  std::printf("\n");
}

const char* const kPhotos[] = {"city", "courtyard", "sunset"};
const char* const kWorlds = "/usr/share/blender/datafiles/studiolights/world/";

int runPhotos(Context& context, uint32_t size) {
  const uint32_t levels = graph::TextureDesc::fullMipCount(size);
  const std::vector<Config> configs = {{"plain IS 1024, all levels", sampled(1024, false)},
                                       {"FIS 256 + tiles (the default before)", fisAt(256)},
                                       {"defaults (quadrature + tiles)", {}},
                                       {"FIS 32 + tiles (a runtime candidate)", fisAt(32)},
                                       {"runtime probes (ibl::runtimeSpecularFilter: FIS 32 doubling a level, no tiles)",
                                        ibl::runtimeSpecularFilter()}};
  std::printf("%u cube, %u levels, 64 texels a level against the photograph's pixels, device %s\n\n", size,
              levels, context.deviceInfo().name.c_str());
  for (const char* photo : kPhotos) {
    bake::Settings bakeSettings;
    bakeSettings.source = bake::Source::Equirect;
    bakeSettings.input = std::string(kWorlds) + photo + ".exr";
    bakeSettings.size = size;
    auto image = loadImage(bakeSettings.input);
    auto baked = image.ok() ? bake::run(context, bakeSettings, [](const std::string&) {})
                            : Result<bake::Results>(image.error());
    if (!baked.ok() || !applyRadiancePolicy(*image, photo).ok()) {
      std::fprintf(stderr, "prism_specular_bench: %s\n",
                   baked.ok() ? "policy" : baked.error().message.c_str());
      return 1;
    }
    const std::vector<test::PhotoPixel> pixels = test::photoPixels(*image);
    printErrorTableHead(photo, levels);
    for (const Config& config : configs) {
      auto chain = test::runSpecularChain(context, baked->environment, levels, config.settings);
      if (!chain.ok()) {
        std::fprintf(stderr, "prism_specular_bench: %s\n", chain.error().message.c_str());
        return 1;
      }
      std::printf("| %s | %.0f |", config.name.c_str(), chain->totalGpuMs);
      for (uint32_t level = 1; level < levels; ++level) {
        auto cube = graph::readFloatCube(vk::stateOf(context), chain->chain, level);
        if (!cube.ok()) return 1;
        std::printf(" %.2f%% |", 100.0 * test::photoSpecularError(*cube, level, levels, pixels));
      }
      std::printf("\n");
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  return 0;
}

int run(Context& context, uint32_t size, int probes) {
  const uint32_t levels = graph::TextureDesc::fullMipCount(size);
  const std::vector<Config> configs = {{"plain IS 1024, all levels", sampled(1024, false)},
                                       {"FIS 256, all levels", sampled(256, true)},
                                       {"FIS 1024, all levels", sampled(1024, true)},
                                       {"FIS 256 + tiles (the default before)", fisAt(256)},
                                       {"defaults (quadrature + tiles)", {}}};
  struct Environment {
    const char* name;
    CubeRgba32f cube;
  };
  const Environment environments[] = {{"sky with a bright sun", test::skyWithSun(size)},
                                      {"high-frequency checker", test::highFrequencyChecker(size)},
                                      {"sky with a tiny 2,000x sun (stress)", test::skyWithTinySun(size)}};
  std::printf("%u cube, %u levels, %d probes per level, device %s\n\n", size, levels, probes,
              context.deviceInfo().name.c_str());
  for (const Environment& environment : environments) {
    printErrorTableHead(environment.name, levels);
    std::vector<std::vector<double>> levelMs;  // per config, for the second table
    for (const Config& config : configs) {
      auto chain = test::runSpecularChain(context, environment.cube, levels, config.settings);
      if (!chain.ok()) {
        std::fprintf(stderr, "prism_specular_bench: %s\n", chain.error().message.c_str());
        return 1;
      }
      auto rms = test::levelErrors(vk::stateOf(context), environment.cube, chain->chain, levels, probes);
      if (!rms.ok()) {
        std::fprintf(stderr, "prism_specular_bench: %s\n", rms.error().message.c_str());
        return 1;
      }
      std::printf("| %s | %.1f |", config.name.c_str(), chain->totalGpuMs);
      for (uint32_t level = 1; level < levels; ++level) std::printf(" %.2f%% |", (*rms)[level] * 100.0);
      std::printf("\n");
      std::fflush(stdout);
      levelMs.push_back(chain->levelGpuMs);
    }
    std::printf("\nGPU ms per level:\n\n| method |");
    for (uint32_t level = 1; level < levels; ++level) std::printf(" level %u |", level);
    std::printf("\n|---|");
    for (uint32_t level = 1; level < levels; ++level) std::printf("---|");
    std::printf("\n");
    for (size_t c = 0; c < configs.size(); ++c) {
      std::printf("| %s |", configs[c].name.c_str());
      for (uint32_t level = 1; level < levels; ++level) std::printf(" %.1f |", levelMs[c][level]);
      std::printf("\n");
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto context = Context::createHeadless();
  if (!context.ok()) {
    std::fprintf(stderr, "prism_specular_bench: %s\n", context.error().message.c_str());
    return 1;
  }
  if (argc > 1 && std::string(argv[1]) == "--photos") {
    return runPhotos(*context, argc > 2 ? uint32_t(std::strtoul(argv[2], nullptr, 10)) : 256);
  }
  const uint32_t size = argc > 1 ? uint32_t(std::strtoul(argv[1], nullptr, 10)) : 128;
  const int probes = argc > 2 ? std::atoi(argv[2]) : 200;
  if (size < 8 || size > 1024 || probes < 1) {
    std::fprintf(stderr, "usage: prism_specular_bench [size 8..1024] [probes >= 1]\n");
    return 2;
  }
  return run(*context, size, probes);
}
