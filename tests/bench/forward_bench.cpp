// The showcase frame as prism-render draws it (room probe captured at 256, the whole
// capture -> prefilter -> forward -> skybox -> tonemap graph): GPU time per pass
// (timestamp queries, median of the runs), the forward pass against a fullscreen pass
// that samples the cube once per pixel (the skybox over an empty scene, same size, same
// run), texture techniques on every sphere against the plain forward pass, and the
// graph's transient memory with and without aliasing. Prints markdown for BENCHMARKS.md.
//
// Usage: prism_forward_bench [WIDTHxHEIGHT=1280x720] [runs=5]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/showcase_scene.hpp"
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
  std::vector<double> fullscreenSample;                  // the skybox over the empty scene
  std::vector<double> emptyForward;                      // the forward pass with nothing to draw: its clears
  std::vector<double> opaqueForward;                     // the forward pass with no transmission
  std::vector<double> msaaForward, msaaSkybox;           // the showcase at 4x MSAA
  std::vector<double> tessellatedForward;                // every sphere tessellated and displaced
  std::vector<std::vector<double>> techniqueForward(techniques.size());  // forward + forward.blended
  std::vector<std::string> order;
  VkDeviceSize peak = 0, unaliased = 0;
  for (int run = 0; run < runs + 1; ++run) {  // the first run warms up
    auto frame = renderer->render(*context, *showcaseGpu, source, settings);
    auto reference = renderer->render(*context, *emptyGpu, source, settings);
    auto opaqueFrame = renderer->render(*context, *opaqueGpu, source, settings);
    if (!opaqueFrame.ok()) return fail(opaqueFrame.error().message);
    render::FrameSettings msaa = settings;
    msaa.forward.samples = passes::ForwardPass::kMsaaSamples;
    auto msaaFrame = renderer->render(*context, *showcaseGpu, source, msaa);
    if (!msaaFrame.ok()) return fail(msaaFrame.error().message);
    auto displacedFrame = renderer->render(*context, *displacedGpu, source, settings);
    if (!displacedFrame.ok()) return fail(displacedFrame.error().message);
    if (!frame.ok()) return fail(frame.error().message);
    if (!reference.ok()) return fail(reference.error().message);
    for (size_t t = 0; t < techniques.size(); ++t) {
      auto techniqueFrame = renderer->render(*context, techniqueGpu[t], source, settings);
      if (!techniqueFrame.ok()) return fail(techniques[t].first + ": " + techniqueFrame.error().message);
      double ms = 0.0;
      for (const graph::PassTiming& pass : techniqueFrame->passTimes) {
        if (pass.pass == "forward" || pass.pass == "forward.blended") ms += pass.milliseconds;
      }
      if (run > 0) techniqueForward[t].push_back(ms);
    }
    if (run == 0) {
      for (const graph::PassTiming& pass : frame->passTimes) order.push_back(pass.pass);
      peak = frame->peakTransientBytes;
      unaliased = frame->unaliasedTransientBytes;
      continue;
    }
    for (const graph::PassTiming& pass : frame->passTimes) passTimes[pass.pass].push_back(pass.milliseconds);
    for (const graph::PassTiming& pass : reference->passTimes) {
      if (pass.pass == "skybox") fullscreenSample.push_back(pass.milliseconds);
      if (pass.pass == "forward") emptyForward.push_back(pass.milliseconds);
    }
    for (const graph::PassTiming& pass : opaqueFrame->passTimes) {
      if (pass.pass == "forward") opaqueForward.push_back(pass.milliseconds);
    }
    for (const graph::PassTiming& pass : displacedFrame->passTimes) {
      if (pass.pass == "forward") tessellatedForward.push_back(pass.milliseconds);
    }
    for (const graph::PassTiming& pass : msaaFrame->passTimes) {
      if (pass.pass == "forward") msaaForward.push_back(pass.milliseconds);
      if (pass.pass == "skybox") msaaSkybox.push_back(pass.milliseconds);
    }
  }
  std::printf("Showcase frame, %ux%u, %s, median of %d runs\n\n", width, height,
              context->deviceInfo().name.c_str(), runs);
  std::printf("| pass | GPU ms |\n| --- | --- |\n");
  double total = 0.0;
  for (const std::string& pass : order) {
    const double ms = median(passTimes[pass]);
    total += ms;
    std::printf("| %s | %.2f |\n", pass.c_str(), ms);
  }
  std::printf("| **all %zu passes** | **%.1f** |\n\n", order.size(), total);
  const double forward = median(passTimes["forward"]), reference = median(fullscreenSample);
  std::printf(
      "forward %.2f ms; fullscreen pass sampling the cube once a pixel (skybox, empty scene) %.2f ms; "
      "ratio %.2f\n",
      forward, reference, forward / reference);
  std::printf(
      "forward with nothing to draw (its depth clear): %.2f ms; with the bottom row opaque: %.2f ms\n",
      median(emptyForward), median(opaqueForward));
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
