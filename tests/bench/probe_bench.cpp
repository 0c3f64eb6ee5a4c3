// Runtime probes (ibl::ProbeSet) on the device: 16 probes in the built-in room, updated
// every frame they can be under a GPU budget of 2%, 5%, 10% and 20% of the showcase
// frame's steady-state GPU time (its forward, skybox and tonemap passes: a running game
// does not re-bake its global probe every frame). Per budget: the probe work each frame
// actually cost (timestamp queries) against the budget, and the measured cost of each
// work item; then the frames a budget takes to refresh 1, 4 and 16 probes. Prints
// markdown for BENCHMARKS.md. With --picture, also renders the room lit by four local
// probes blended over the room's global probe (the README's picture).
//
// Usage: prism_probe_bench [frames=36] [--picture FILE.png]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "graph/execute_one_shot.hpp"
#include "prism/ibl/probe_set.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/showcase_scene.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"

namespace {

using namespace prism;

int fail(const std::string& message) {
  std::fprintf(stderr, "prism_probe_bench: %s\n", message.c_str());
  return 1;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

// 16 probes on a 4 x 4 grid over the room's floor, each lighting its cell and half a metre
// around it, box-projected against the room.
std::vector<ibl::ProbeDesc> roomGrid(uint32_t count) {
  std::vector<ibl::ProbeDesc> probes;
  for (uint32_t i = 0; i < count; ++i) {
    const float x = -2.25f + 1.5f * float(i % 4), z = -2.25f + 1.5f * float(i / 4 % 4);
    ibl::ProbeDesc probe;
    probe.position = {x, -1.5f, z};
    probe.influence = {{x - 1.0f, -3.0f, z - 1.0f}, {x + 1.0f, 3.0f, z + 1.0f}, 0.5f, float(i % 4)};
    probe.boxProjection = true;
    probe.projectionMin = glm::vec3(-3.0f);
    probe.projectionMax = glm::vec3(3.0f);
    probe.schedule = {float(1 + i % 4), ibl::ProbeUpdate::EveryNFrames, 1};
    probes.push_back(probe);
  }
  return probes;
}

const char* const kItemNames[] = {"capture face", "mip chain + level 0", "prefilter level", "irradiance"};

struct FrameRun {
  double probeMs = 0.0;    // the probe passes' GPU time
  double plannedMs = 0.0;  // what the cost model planned
};

// One frame of `set` alone: plan, record, submit, time, feed the cost model.
Result<FrameRun> runFrame(Context& context, graph::GraphResources& resources, ibl::ProbeSet& set, uint64_t frame,
                          const SceneView& view, double budget) {
  graph::FrameGraph graph;
  set.add(graph, frame, view, budget);
  FrameRun run;
  for (const ibl::ProbeWorkItem& item : set.planned()) run.plannedMs += set.scheduler().cost(item);
  PRISM_TRY(graph.compile(resources));
  PRISM_TRY(graph::executeOneShot(vk::stateOf(context), graph, resources, "probe_bench.frame"));
  if (set.planned().empty()) return run;
  PRISM_TRY_ASSIGN(const std::vector<graph::PassTiming> timings, resources.passTimings());
  set.measured(timings);
  const std::string prefix = set.desc().name + ".";
  for (const graph::PassTiming& timing : timings)
    if (timing.pass.rfind(prefix, 0) == 0) run.probeMs += timing.milliseconds;
  return run;
}

Result<ibl::ProbeSet> makeSet(Context& context, const std::string& name, const std::vector<ibl::ProbeDesc>& probes) {
  ibl::ProbeSetDesc desc;
  desc.name = name;
  desc.capacity = 16;
  PRISM_TRY_ASSIGN(ibl::ProbeSet set, ibl::ProbeSet::create(context, desc));
  for (const ibl::ProbeDesc& probe : probes) PRISM_TRY(set.addProbe(probe));
  return set;
}

// The room from a corner, lit by four probes near its objects over the room's own probe.
Status renderPicture(Context& context, const render::OfflineRenderer& renderer, const scene::GpuScene& room,
                     const glm::vec3& roomProbe, const char* path) {
  std::vector<ibl::ProbeDesc> probes;
  const glm::vec3 places[] = {{1.6f, -2.0f, 1.2f}, {-1.5f, -2.0f, 1.4f}, {-1.8f, -1.5f, -1.8f}, {1.2f, -2.0f, -1.6f}};
  for (const glm::vec3& place : places) {
    ibl::ProbeDesc probe;
    probe.position = place + glm::vec3(0.0f, 1.2f, 0.0f);  // above the object, not inside it
    probe.influence = {place - glm::vec3(1.4f, 1.0f, 1.4f), place + glm::vec3(1.4f, 2.0f, 1.4f), 0.6f, 0.0f};
    probe.boxProjection = true;
    probe.projectionMin = glm::vec3(-3.0f);
    probe.projectionMax = glm::vec3(3.0f);
    probes.push_back(probe);
  }
  ibl::ProbeSetDesc desc;
  desc.name = "picture";
  desc.capacity = 4;
  desc.size = 128;
  desc.irradianceSize = 16;
  PRISM_TRY_ASSIGN(ibl::ProbeSet set, ibl::ProbeSet::create(context, desc));
  for (const ibl::ProbeDesc& probe : probes) {
    PRISM_TRY_ASSIGN(const uint32_t index, set.addProbe(probe));
    set.updateNow(index);
  }
  graph::GraphResources resources(context);
  graph::FrameGraph first;
  set.add(first, 1, room.view(), 0.0);  // every cycle whole: the probes go live next frame
  PRISM_TRY(first.compile(resources));
  PRISM_TRY(graph::executeOneShot(vk::stateOf(context), first, resources, "probe_bench.picture_probes"));

  render::FrameSettings settings;
  settings.width = 960;
  settings.height = 540;
  settings.forward.camera =
      math::lookAtCamera({2.6f, 0.4f, 2.7f}, {-0.4f, -2.0f, -0.2f}, 1.0f, 960.0f / 540.0f, 0.05f, 20.0f);
  settings.forward.diffuse = passes::DiffuseSource::IrradianceCube;
  settings.localProbes = [&](graph::FrameGraph& graph) { return set.add(graph, 2, room.view(), 0.0); };
  PRISM_TRY_ASSIGN(const render::Frame frame,
                   renderer.render(context, resources, room, render::EnvironmentSource::capture(room, roomProbe, 128),
                                   settings));
  return writePng(path, frame.image);
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t frames = 36;
  const char* picture = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--picture") == 0 && i + 1 < argc) {
      picture = argv[++i];
    } else if (std::sscanf(argv[i], "%u", &frames) != 1 || frames < 4) {
      return fail("usage: prism_probe_bench [frames >= 4] [--picture FILE.png]");
    }
  }
  auto context = Context::createHeadless();
  if (!context.ok()) return fail(context.error().message);
  auto renderer = render::OfflineRenderer::create(*context);
  if (!renderer.ok()) return fail(renderer.error().message);
  const scene::Scene room = scene::defaultScene(), showcase = scene::showcaseScene();
  auto roomGpu = scene::GpuScene::upload(*context, room);
  auto showcaseGpu = scene::GpuScene::upload(*context, showcase);
  if (!roomGpu.ok() || !showcaseGpu.ok()) return fail("scene upload failed");

  if (picture) {
    if (const Status drawn = renderPicture(*context, *renderer, *roomGpu, room.probe, picture); !drawn.ok())
      return fail(drawn.error().message);
    std::printf("wrote %s\n", picture);
    return 0;
  }

  // The showcase frame's steady state: median of 3 after a warm-up.
  render::FrameSettings showcaseFrame;
  showcaseFrame.forward.camera = showcase.cameras.front().viewCamera(1280.0f / 720.0f);
  graph::GraphResources frameResources(*context);
  frameResources.enableTimestamps(true);
  std::vector<double> steady;
  for (int run = 0; run < 4; ++run) {
    auto frame = renderer->render(*context, frameResources, *showcaseGpu,
                                  render::EnvironmentSource::capture(*roomGpu, room.probe, 256), showcaseFrame);
    if (!frame.ok()) return fail(frame.error().message);
    double ms = 0.0;
    for (const graph::PassTiming& pass : frame->passTimes) {
      if (pass.pass.rfind("forward", 0) == 0 || pass.pass.rfind("skybox", 0) == 0 || pass.pass.rfind("tonemap", 0) == 0)
        ms += pass.milliseconds;
    }
    if (run > 0) steady.push_back(ms);
  }
  const double frameMs = median(steady);
  std::printf("device %s; showcase frame 1280x720, steady state (forward, skybox, tonemap): %.1f ms GPU\n",
              context->deviceInfo().name.c_str(), frameMs);
  const ibl::ProbeSetDesc defaults;
  std::printf("16 probes, %u x %u faces (runtimeSpecularFilter), irradiance %u a side, every probe due every "
              "frame; %u frames a budget, the first 4 (costs being learnt, the device's shader compiles) left out "
              "of the figures\n\n",
              defaults.size, defaults.size, defaults.irradianceSize, frames);

  const std::vector<ibl::ProbeDesc> grid = roomGrid(16);
  std::map<ibl::ProbeWork, std::vector<double>> itemCosts;
  std::printf("| budget | ms | probe GPU ms a frame (median, max) | max / budget | frames over budget + 1 item | "
              "cycles completed |\n|---|---|---|---|---|---|\n");
  std::vector<std::pair<double, std::map<ibl::ProbeWork, double>>> learnt;  // budget, cost per kind
  for (const double share : {0.02, 0.05, 0.10, 0.20}) {
    const double budget = share * frameMs;
    auto set = makeSet(*context, "bench" + std::to_string(int(share * 100)), grid);
    if (!set.ok()) return fail(set.error().message);
    graph::GraphResources resources(*context);
    resources.enableTimestamps(true);
    std::vector<double> probeMs;
    double largestItem = 0.0;
    uint32_t over = 0;
    for (uint64_t frame = 1; frame <= frames; ++frame) {
      auto run = runFrame(*context, resources, *set, frame, roomGpu->view(), budget);
      if (!run.ok()) return fail(run.error().message);
      if (frame <= 4) continue;
      probeMs.push_back(run->probeMs);
      for (uint32_t kind = 0; kind < ibl::kProbeWorkKinds; ++kind) {
        for (uint32_t index = 0; index < 8; ++index)
          largestItem = std::max(largestItem, set->scheduler().cost({0, ibl::ProbeWork(kind), index}));
      }
      if (run->probeMs > budget + largestItem) ++over;
    }
    uint64_t cycles = 0;
    for (uint32_t i = 0; i < set->probeCount(); ++i) cycles += set->generation(i);
    const double worst = *std::max_element(probeMs.begin(), probeMs.end());
    std::printf("| %.0f%% | %.2f | %.2f, %.2f | %.2f | %u of %zu | %llu |\n", share * 100, budget, median(probeMs),
                worst, worst / budget, over, probeMs.size(), static_cast<unsigned long long>(cycles));
    std::map<ibl::ProbeWork, double> costs;
    for (uint32_t kind = 0; kind < ibl::kProbeWorkKinds; ++kind)
      costs[ibl::ProbeWork(kind)] = set->scheduler().cost({0, ibl::ProbeWork(kind), 1});
    learnt.push_back({budget, costs});
  }

  std::printf("\nMeasured cost per work item (the cost model after the 10%% run; levels are level 1's):\n\n"
              "| item | GPU ms |\n|---|---|\n");
  for (const auto& [kind, ms] : learnt[2].second) std::printf("| %s | %.2f |\n", kItemNames[uint32_t(kind)], ms);

  std::printf("\nFrames until every probe has a first version (10%% budget, costs learnt above):\n\n"
              "| probes | frames |\n|---|---|\n");
  for (const uint32_t count : {1u, 4u, 16u}) {
    auto set = makeSet(*context, "refresh" + std::to_string(count), roomGrid(count));
    if (!set.ok()) return fail(set.error().message);
    for (const auto& [kind, ms] : learnt[2].second) set->scheduler().setCost(kind, ms);
    graph::GraphResources resources(*context);
    resources.enableTimestamps(true);
    uint64_t frame = 1;
    const auto allLive = [&] {
      for (uint32_t i = 0; i < set->probeCount(); ++i)
        if (set->generation(i) == 0) return false;
      return true;
    };
    for (; !allLive() && frame < 2000; ++frame) {
      auto run = runFrame(*context, resources, *set, frame, roomGpu->view(), learnt[2].first);
      if (!run.ok()) return fail(run.error().message);
    }
    std::printf("| %u | %llu |\n", count, static_cast<unsigned long long>(frame - 1));
  }
  return 0;
}
