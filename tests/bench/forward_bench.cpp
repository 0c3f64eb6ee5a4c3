// The showcase frame as prism-render draws it (room probe captured at 256, the whole
// capture -> prefilter -> forward -> skybox -> tonemap graph): GPU time per pass
// (timestamp queries, median of the runs), the forward pass against the fixed one-fetch
// reference (one_fetch_reference.hpp: one cube textureLod a pixel into the forward
// pass's colour format, same size, same run), texture techniques on every sphere against
// the plain forward pass, and the graph's transient memory with and without aliasing.
// Prints markdown for BENCHMARKS.md.
//
// Usage: prism_forward_bench [WIDTHxHEIGHT=1280x720] [runs=5]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graph/execute_one_shot.hpp"
#include "prism/ibl/probe_set.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/showcase_scene.hpp"
#include "prism/try.hpp"
#include "one_fetch_reference.hpp"
#include "scene/volume_texture.hpp"
#include "vk/context_state.hpp"

namespace {

using namespace prism;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

int fail(const std::string& message) {
  std::fprintf(stderr, "prism_forward_bench: %s\n", message.c_str());
  return 1;
}

// prism-viewer's live probes: one a quadrant of the built-in room (a 6 m box), box-projected
// against the room, captured once before the frames are measured.
Result<ibl::ProbeSet> roomQuadrantProbes(Context& context, graph::GraphResources& resources, const SceneView& room) {
  ibl::ProbeSetDesc desc;
  desc.name = "bench.room_probes";
  desc.capacity = 4;
  PRISM_TRY_ASSIGN(ibl::ProbeSet set, ibl::ProbeSet::create(context, desc));
  constexpr float kHalf = 3.0f;
  for (const float x : {-1.5f, 1.5f}) {
    for (const float z : {-1.5f, 1.5f}) {
      ibl::ProbeDesc probe;
      probe.position = {x, -1.5f, z};
      probe.influence.boxMin = {x < 0 ? -kHalf : 0.0f, -kHalf, z < 0 ? -kHalf : 0.0f};
      probe.influence.boxMax = {x < 0 ? 0.0f : kHalf, kHalf, z < 0 ? 0.0f : kHalf};
      probe.influence.blendDistance = 0.6f;
      probe.boxProjection = true;
      probe.projectionMin = glm::vec3(-kHalf);
      probe.projectionMax = glm::vec3(kHalf);
      PRISM_TRY_ASSIGN(const uint32_t index, set.addProbe(probe));
      set.updateNow(index);
    }
  }
  graph::FrameGraph graph;
  set.add(graph, 1, room, 0.0);  // every cycle whole: the probes are live from the next frame
  PRISM_TRY(graph.compile(resources));
  PRISM_TRY(graph::executeOneShot(vk::stateOf(context), graph, resources, "bench.room_probes"));
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned width = 1280, height = 720;
  if (argc > 1 && std::sscanf(argv[1], "%ux%u", &width, &height) != 2) return fail("expected WIDTHxHEIGHT");
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  auto context = Context::createHeadless();
  if (!context.ok()) return fail(context.error().message);
  auto renderer = render::OfflineRenderer::create(*context);
  if (!renderer.ok()) return fail(renderer.error().message);
  const scene::Scene showcase = scene::showcaseScene(), room = scene::defaultScene();
  scene::Scene empty = showcase, opaque = showcase;
  empty.instances.clear();
  for (scene::Material& m : opaque.materials) m.transmission = 0.0f;  // the bottom row as plain dielectrics
  // The same scene with every sphere displaced through tessellation by a rippled height map.
  scene::Scene displaced = showcase;
  ImageRgba32f ripples = ImageRgba32f::filled(64, 64, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 64; ++x)
      ripples.at(x, y)[0] = 0.5f + 0.5f * std::sin(0.8f * float(x)) * std::sin(0.4f * float(y));
  }
  displaced.images.push_back(ripples);
  displaced.textures.push_back(scene::Texture{0});
  for (scene::Material& m : displaced.materials) {
    m.displacement = scene::Displacement::Tessellation;
    m.displacementScale = 0.03f;
    m.heightTexture.texture = 0;
  }
  // Texture techniques, each on every sphere of the showcase (the forward passes' time
  // against the plain showcase's, same run). Parallax with and without self-shadowing
  // has one directional light (shadows are per punctual light); BLEND draws in
  // forward.blended.
  auto everyMaterial = [&](scene::Scene scene, auto change) {
    for (scene::Material& m : scene.materials) change(m);
    return scene;
  };
  scene::Scene tiles = showcase;
  tiles.images.push_back(ripples);
  tiles.textures.push_back(scene::Texture{0});
  tiles.volumes.push_back(
      scene::bakeVolume({scene::Pattern::Marble, glm::vec3(1.0f), glm::vec3(0.2f), 3.0f, 5}, 32));
  const scene::Light sun{"sun",           scene::LightType::Directional,
                         glm::vec3(1.0f), 2.0f,
                         glm::vec3(0.0f), glm::normalize(glm::vec3(1.0f, -0.6f, -0.7f))};
  scene::Scene lit = tiles;
  lit.lights.push_back(sun);
  auto parallax = [&](bool shadows) {
    return everyMaterial(lit, [&](scene::Material& m) {
      m.transmission = 0.0f;
      m.heightTexture.texture = 0;
      m.displacementScale = 0.04f;
      m.parallax = scene::Parallax::Occlusion;
      m.parallaxShadows = shadows;
    });
  };
  const std::vector<std::pair<std::string, scene::Scene>> techniques = {
      {"fBm, 5 octaves (procedural)",
       everyMaterial(tiles,
                     [](scene::Material& m) {
                       m.procedural = {scene::Pattern::Fbm, glm::vec3(1.0f), glm::vec3(0.2f), 4.0f, 5};
                     })},
      {"marble volume texture (32^3)",
       everyMaterial(tiles,
                     [](scene::Material& m) {
                       m.volumeTexture = {0, glm::vec3(1.0f), glm::vec3(0.5f)};
                     })},
      {"light map", everyMaterial(tiles, [](scene::Material& m) { m.lightMapTexture.texture = 0; })},
      {"alpha BLEND (alpha 0.5)", everyMaterial(tiles,
                                                [](scene::Material& m) {
                                                  m.alphaMode = scene::AlphaMode::Blend;
                                                  m.baseColor.a = 0.5f;
                                                })},
      {"one directional light (reference for the next two)",
       everyMaterial(lit, [](scene::Material& m) { m.transmission = 0.0f; })},
      {"parallax occlusion, one light", parallax(false)},
      {"parallax occlusion + self-shadowing, one light", parallax(true)},
  };
  std::vector<scene::GpuScene> techniqueGpu;
  for (const auto& [name, scene] : techniques) {
    auto uploaded = scene::GpuScene::upload(*context, scene);
    if (!uploaded.ok()) return fail(name + ": " + uploaded.error().message);
    techniqueGpu.push_back(std::move(uploaded).value());
  }
  auto showcaseGpu = scene::GpuScene::upload(*context, showcase);
  auto emptyGpu = scene::GpuScene::upload(*context, empty);
  auto opaqueGpu = scene::GpuScene::upload(*context, opaque);
  auto displacedGpu = scene::GpuScene::upload(*context, displaced);
  if (!displacedGpu.ok()) return fail(displacedGpu.error().message);
  auto roomGpu = scene::GpuScene::upload(*context, room);
  if (!showcaseGpu.ok() || !emptyGpu.ok() || !opaqueGpu.ok() || !roomGpu.ok())
    return fail("scene upload failed");

  const render::EnvironmentSource source = render::EnvironmentSource::capture(*roomGpu, room.probe, 256);
  render::FrameSettings settings;
  settings.width = width;
  settings.height = height;
  settings.forward.camera = showcase.cameras.front().viewCamera(float(width) / float(height));

  std::map<std::string, std::vector<double>> passTimes;  // showcase frame
  std::vector<double> oneFetch;                          // the fixed reference pass
  std::vector<double> fullscreenSample;                  // the skybox over the empty scene
  std::vector<double> emptyForward;                      // the forward pass with nothing to draw: its clears
  std::vector<double> opaqueForward;                     // the forward pass with no transmission
  std::vector<double> msaaForward, msaaSkybox;           // the showcase at 4x MSAA
  std::vector<double> tessellatedForward;                // every sphere tessellated and displaced
  std::vector<double> roomLocal, roomGlobal;             // the viewer's room view with and without its probes
  std::vector<std::vector<double>> techniqueForward(techniques.size());  // forward + forward.blended
  std::vector<std::string> order;
  std::vector<double> graphTotal;  // the whole showcase graph's GPU ms, per run
  VkDeviceSize peak = 0, unaliased = 0;
  graph::GraphResources roomResources(*context);
  roomResources.enableTimestamps(true);
  auto roomProbes = roomQuadrantProbes(*context, roomResources, roomGpu->view());
  if (!roomProbes.ok()) return fail(roomProbes.error().message);
  render::FrameSettings roomView;
  roomView.width = width;
  roomView.height = height;
  roomView.forward.camera =
      math::lookAtCamera({-2.8f, -0.3f, 2.8f}, {0.4f, -2.2f, -0.4f}, 0.837758f /* 48 degrees */,
                         float(width) / float(height), 0.05f, 30.0f);  // prism-viewer's opening view
  const render::EnvironmentSource roomSource = render::EnvironmentSource::capture(*roomGpu, room.probe, 128);
  uint64_t roomFrame = 2;
  CubeRgba32f referenceCube{256, {}};
  for (ImageRgba32f& face : referenceCube.faces) face = ImageRgba32f::filled(256, 256, 0.5f, 0.4f, 0.3f, 1.0f);
  auto oneFetchReference = bench::OneFetchReference::create(*context, referenceCube);
  if (!oneFetchReference.ok()) return fail(oneFetchReference.error().message);
  // Each frame keeps its graph resources from run to run, as a running game does (and so
  // no pass is timed touching new memory).
  std::vector<std::unique_ptr<graph::GraphResources>> frameResources;
  auto kept = [&](size_t frame) -> graph::GraphResources& {
    while (frameResources.size() <= frame) {
      frameResources.push_back(std::make_unique<graph::GraphResources>(*context));
      frameResources.back()->enableTimestamps(true);
    }
    return *frameResources[frame];
  };
  // Each scenario renders runs + 1 frames in a row, the first a warm-up: lavapipe compiles a
  // pipeline's fragment code at its first draws and keeps a bounded cache of it, so the
  // frames of other scenarios in between would have it recompiled inside the timed pass (a
  // game repeats one frame). The one-fetch reference is measured just before each frame.
  const glm::mat4 referenceRays = glm::inverse(settings.forward.camera.viewProjection());
  auto timed = [&](auto draw, auto take) -> Status {
    for (int run = 0; run <= runs; ++run) {
      PRISM_TRY_ASSIGN(const double referenceMs, oneFetchReference->measure(referenceRays, width, height));
      PRISM_TRY_ASSIGN(const render::Frame frame, draw());
      if (run > 0) take(frame, referenceMs);
    }
    return {};
  };
  auto forwardMs = [](const render::Frame& frame, bool blended = false) {
    double ms = 0.0;
    for (const graph::PassTiming& pass : frame.passTimes)
      if (pass.pass == "forward" || (blended && pass.pass == "forward.blended")) ms += pass.milliseconds;
    return ms;
  };
  std::vector<double> opaqueRef, roomLocalRef, roomGlobalRef;
  Status measured = timed([&] { return renderer->render(*context, kept(0), *showcaseGpu, source, settings); },
                          [&](const render::Frame& frame, double referenceMs) {
                            oneFetch.push_back(referenceMs);
                            if (order.empty()) {
                              for (const graph::PassTiming& pass : frame.passTimes) order.push_back(pass.pass);
                              peak = frame.peakTransientBytes;
                              unaliased = frame.unaliasedTransientBytes;
                            }
                            double frameMs = 0.0;
                            for (const graph::PassTiming& pass : frame.passTimes) {
                              passTimes[pass.pass].push_back(pass.milliseconds);
                              frameMs += pass.milliseconds;
                            }
                            graphTotal.push_back(frameMs);
                          });
  if (measured.ok())
    measured = timed([&] { return renderer->render(*context, kept(1), *emptyGpu, source, settings); },
                     [&](const render::Frame& frame, double) {
                       for (const graph::PassTiming& pass : frame.passTimes)
                         if (pass.pass == "skybox") fullscreenSample.push_back(pass.milliseconds);
                       emptyForward.push_back(forwardMs(frame));
                     });
  if (measured.ok())
    measured = timed([&] { return renderer->render(*context, kept(2), *opaqueGpu, source, settings); },
                     [&](const render::Frame& frame, double referenceMs) {
                       opaqueForward.push_back(forwardMs(frame));
                       opaqueRef.push_back(referenceMs);
                     });
  render::FrameSettings msaa = settings;
  msaa.forward.samples = passes::ForwardPass::kMsaaSamples;
  if (measured.ok())
    measured = timed([&] { return renderer->render(*context, kept(3), *showcaseGpu, source, msaa); },
                     [&](const render::Frame& frame, double) {
                       msaaForward.push_back(forwardMs(frame));
                       for (const graph::PassTiming& pass : frame.passTimes)
                         if (pass.pass == "skybox") msaaSkybox.push_back(pass.milliseconds);
                     });
  if (measured.ok())
    measured = timed([&] { return renderer->render(*context, kept(4), *displacedGpu, source, settings); },
                     [&](const render::Frame& frame, double) { tessellatedForward.push_back(forwardMs(frame)); });
  for (size_t t = 0; t < techniques.size() && measured.ok(); ++t) {
    measured = timed([&] { return renderer->render(*context, kept(5 + t), techniqueGpu[t], source, settings); },
                     [&](const render::Frame& frame, double) { techniqueForward[t].push_back(forwardMs(frame, true)); });
  }
  for (const bool withProbes : {true, false}) {
    if (!measured.ok()) break;
    render::FrameSettings view = roomView;
    if (withProbes)
      view.localProbes = [&](graph::FrameGraph& graph) { return roomProbes->add(graph, roomFrame++, roomGpu->view(), 0.0); };
    measured = timed([&] { return renderer->render(*context, roomResources, *roomGpu, roomSource, view); },
                     [&](const render::Frame& frame, double referenceMs) {
                       (withProbes ? roomLocal : roomGlobal).push_back(forwardMs(frame));
                       (withProbes ? roomLocalRef : roomGlobalRef).push_back(referenceMs);
                     });
  }
  if (!measured.ok()) return fail(measured.error().message);
  std::printf("Forward pass, %ux%u, %s: each run (after a warm-up frame of each scenario), ratios to the "
              "one-fetch reference measured just before each frame (the reference column: the showcase's)\n\n",
              width, height, context->deviceInfo().name.c_str());
  std::printf(
      "| run | reference ms | showcase ms (x ref) | bottom row opaque ms (x ref) | glass / opaque | room, 4 local "
      "probes ms (x ref) | room, none ms (x ref) | local / none | whole graph ms |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  std::vector<double> showcaseRatio, opaqueRatio, glassRatio, roomLocalRatio, roomGlobalRatio, roomRatio;
  for (int run = 0; run < runs; ++run) {
    const double ref = oneFetch[run], show = passTimes["forward"][run], flat = opaqueForward[run];
    const double local = roomLocal[run], global = roomGlobal[run];
    showcaseRatio.push_back(show / ref);
    opaqueRatio.push_back(flat / opaqueRef[run]);
    glassRatio.push_back(show / flat);
    roomLocalRatio.push_back(local / roomLocalRef[run]);
    roomGlobalRatio.push_back(global / roomGlobalRef[run]);
    roomRatio.push_back(local / global);
    std::printf("| %d | %.2f | %.2f (%.2fx) | %.2f (%.2fx) | %.2f | %.2f (%.2fx) | %.2f (%.2fx) | %.2f | %.1f |\n",
                run + 1, ref, show, show / ref, flat, opaqueRatio.back(), show / flat, local, roomLocalRatio.back(),
                global, roomGlobalRatio.back(), local / global, graphTotal[run]);
  }
  std::printf("| **median** | %.2f | %.2fx | %.2fx | %.2f | %.2fx | %.2fx | %.2f | %.1f |\n\n", median(oneFetch),
              median(showcaseRatio), median(opaqueRatio), median(glassRatio), median(roomLocalRatio),
              median(roomGlobalRatio), median(roomRatio), median(graphTotal));
  std::printf("summary: showcase=%.3f opaque=%.3f glass=%.3f room_local=%.3f room_none=%.3f room_ratio=%.3f "
              "graph_ms=%.1f reference_ms=%.3f\n\n",
              median(showcaseRatio), median(opaqueRatio), median(glassRatio), median(roomLocalRatio),
              median(roomGlobalRatio), median(roomRatio), median(graphTotal), median(oneFetch));
  std::printf("Showcase frame, %ux%u, median of %d runs\n\n", width, height, runs);
  std::printf("| pass | GPU ms |\n| --- | --- |\n");
  double total = 0.0;
  for (const std::string& pass : order) {
    const double ms = median(passTimes[pass]);
    total += ms;
    std::printf("| %s | %.2f |\n", pass.c_str(), ms);
  }
  std::printf("| **all %zu passes** | **%.1f** |\n\n", order.size(), total);
  const double forward = median(passTimes["forward"]), reference = median(oneFetch);
  const double opaqueMs = median(opaqueForward);
  std::printf("one-fetch reference (one cube textureLod a pixel, %ux%u, RGBA32F): %.2f ms\n", width, height,
              reference);
  std::printf("| forward pass | ms | x reference |\n| --- | --- | --- |\n");
  std::printf("| showcase | %.2f | %.2f |\n", forward, forward / reference);
  std::printf("| showcase, the bottom row opaque | %.2f | %.2f |\n", opaqueMs, opaqueMs / reference);
  std::printf("| skybox over the empty scene | %.2f | %.2f |\n", median(fullscreenSample),
              median(fullscreenSample) / reference);
  std::printf("| the viewer's room, four local probes blended | %.2f | %.2f |\n", median(roomLocal),
              median(roomLocal) / reference);
  std::printf("| the viewer's room, no local probes | %.2f | %.2f |\n", median(roomGlobal),
              median(roomGlobal) / reference);
  std::printf("glass (the showcase) / the bottom row opaque: %.2f\n", forward / opaqueMs);
  std::printf("the room with its local probes / without: %.2f\n", median(roomLocal) / median(roomGlobal));
  std::printf("forward with nothing to draw (its depth clear): %.2f ms\n", median(emptyForward));
  std::printf("4x MSAA: forward %.2f ms, skybox with the resolve %.2f ms\n", median(msaaForward),
              median(msaaSkybox));
  std::printf(
      "tessellated displacement (every sphere, 8-px edges): forward %.2f ms, %.2fx the plain forward pass\n",
      median(tessellatedForward), median(tessellatedForward) / forward);
  std::printf("\n| technique on every sphere | forward ms | x plain forward |\n| --- | --- | --- |\n");
  for (size_t t = 0; t < techniques.size(); ++t) {
    const double ms = median(techniqueForward[t]);
    std::printf("| %s | %.2f | %.2f |\n", techniques[t].first.c_str(), ms, ms / forward);
  }
  std::printf("\ntransient memory: %.1f MiB with aliasing, %.1f MiB without (%.0f%%)\n",
              double(peak) / (1 << 20), double(unaliased) / (1 << 20),
              100.0 * double(peak) / double(unaliased));
  return 0;
}
