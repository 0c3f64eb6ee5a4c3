// Soak: the showcase frame (the room captured into a probe, prefiltered, the forward pass,
// skybox and tonemap, read back) declared, compiled and executed again and again on one
// context and one set of graph resources, as a host's frame loop rebuilds its graph every
// frame. Every `every` frames it prints host RSS, the host allocations live through the
// context's VkAllocationCallbacks (every live Vulkan object holds some), device memory
// reserved and in use, and the Vulkan objects the graph resources have created so far;
// after warm-up every figure but the last must stay flat. The last grows by the views of
// each frame's new output image (render() creates it per frame), released as they go.
// Prints markdown for BENCHMARKS.md.
//
// Usage: prism_soak_bench [frames=10000] [WIDTHxHEIGHT=96x54] [cube=16] [every=1000]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "counting_allocator.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/showcase_scene.hpp"

namespace {

using namespace prism;

int fail(const std::string& message) {
  std::fprintf(stderr, "prism_soak_bench: %s\n", message.c_str());
  return 1;
}

// VmRSS of this process, in KiB (0 if /proc is not there).
uint64_t residentKiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtoull(line.c_str() + 6, nullptr, 10);
  }
  return 0;
}

struct Sample {
  uint64_t frame, rssKiB, liveAllocations, reserved, inUse, objects;
};

}  // namespace

int main(int argc, char** argv) {
  const uint64_t frames = argc > 1 ? std::max(1ull, std::strtoull(argv[1], nullptr, 10)) : 10000;
  unsigned width = 96, height = 54;
  if (argc > 2 && std::sscanf(argv[2], "%ux%u", &width, &height) != 2) return fail("expected WIDTHxHEIGHT");
  const uint32_t cube = argc > 3 ? uint32_t(std::max(4, std::atoi(argv[3]))) : 16;
  const uint64_t every = argc > 4 ? std::max(1ull, std::strtoull(argv[4], nullptr, 10)) : 1000;

  test::CountingAllocator counter;
  HeadlessContextOptions options;
  options.allocationCallbacks = counter.callbacks();
  auto context = Context::createHeadless(options);
  if (!context) return fail(context.error().message);
  auto renderer = render::OfflineRenderer::create(*context);
  if (!renderer) return fail(renderer.error().message);
  const scene::Scene showcase = scene::showcaseScene(), room = scene::defaultScene();
  auto showcaseGpu = scene::GpuScene::upload(*context, showcase);
  auto roomGpu = scene::GpuScene::upload(*context, room);
  if (!showcaseGpu || !roomGpu) return fail("scene upload failed");
  render::FrameSettings settings;
  settings.width = width;
  settings.height = height;
  settings.forward.camera = showcase.cameras.front().viewCamera(float(width) / float(height));
  const render::EnvironmentSource environment =
      render::EnvironmentSource::capture(*roomGpu, room.probe, cube);
  graph::GraphResources resources(*context);

  std::printf("Soak: %llu showcase frames at %ux%u, room probe %u, on %s\n\n", (unsigned long long)frames,
              width, height, cube, context->deviceInfo().name.c_str());
  std::printf(
      "| frame | host RSS (MiB) | live host allocations (callbacks) | device reserved (MiB) | "
      "device in use (MiB) | Vulkan objects the graph created, cumulative |\n|---|---|---|---|---|---|\n");
  Sample warm{}, last{};
  for (uint64_t frame = 1; frame <= frames; ++frame) {
    const auto rendered = renderer->render(*context, resources, *showcaseGpu, environment, settings);
    if (!rendered) return fail("frame " + std::to_string(frame) + ": " + rendered.error().message);
    if (frame == 1 || frame % every == 0 || frame == frames) {
      const graph::GraphResourceStats& stats = resources.stats();
      last = {frame,
              residentKiB(),
              counter.liveAllocations(),
              context->deviceBytesReserved(),
              context->deviceBytesInUse(),
              stats.imagesCreated + stats.imageViewsCreated + stats.buffersCreated + stats.heapsAllocated};
      if (warm.frame == 0 && frame >= std::min<uint64_t>(every, frames)) warm = last;
      std::printf("| %llu | %.1f | %llu | %.1f | %.1f | %llu |\n", (unsigned long long)frame,
                  last.rssKiB / 1024.0, (unsigned long long)last.liveAllocations, last.reserved / 1048576.0,
                  last.inUse / 1048576.0, (unsigned long long)last.objects);
      std::fflush(stdout);
    }
  }
  std::printf(
      "\nFrom frame %llu to %llu: host RSS %+.1f MiB, live host allocations %+lld, device reserved "
      "%+.1f MiB, Vulkan objects created %+lld\n",
      (unsigned long long)warm.frame, (unsigned long long)last.frame,
      (double(last.rssKiB) - double(warm.rssKiB)) / 1024.0,
      (long long)last.liveAllocations - (long long)warm.liveAllocations,
      (double(last.reserved) - double(warm.reserved)) / 1048576.0,
      (long long)last.objects - (long long)warm.objects);
  return 0;
}
