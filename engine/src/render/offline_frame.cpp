#include "prism/render/offline_frame.hpp"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cstring>
#include <optional>

#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "prism/passes/lit_view.hpp"
#include "prism/try.hpp"

namespace prism::render {
namespace {

using graph::TextureDesc;

// The frame's output: 8-bit sRGB or RGBA32F (linear), readable once the graph is done.
Result<vk::Image> createOutput(vk::ContextState& state, const FrameSettings& settings) {
  if (settings.linearOutput) {
    return graph::createFloatTexture(
        state, TextureDesc::image2D(passes::TonemapPass::kLinearFormat, settings.width, settings.height), {},
        "frame.output");
  }
  vk::ImageDesc desc;
  desc.format = passes::TonemapPass::kDisplayFormat;
  desc.extent = {settings.width, settings.height, 1};
  desc.usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  return vk::createImage(state, desc, "frame.output");
}

Result<ImageRgba32f> readOutput(vk::ContextState& state, const vk::Image& output,
                                const FrameSettings& settings) {
  if (settings.linearOutput) return graph::readFloatTexture(state, output, 0, 0);
  PRISM_TRY_ASSIGN(const std::vector<std::byte> bytes,
                   vk::readImage(state, output, 0, 0, graph::kSampledRest));
  ImageRgba32f image = ImageRgba32f::filled(settings.width, settings.height, 0, 0, 0, 1);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float encoded = float(uint8_t(bytes[i])) / 255.0f;
    image.pixels[i] = i % 4 == 3 ? encoded : srgbToLinear(encoded);
  }
  return image;
}

}  // namespace

Result<OfflineRenderer> OfflineRenderer::create(Context& context) {
  OfflineRenderer renderer;
  PRISM_TRY_ASSIGN(renderer.probe_, ibl::ProbePasses::create(context));
  PRISM_TRY_ASSIGN(renderer.capture_, passes::CubemapCapture::create(context));
  PRISM_TRY_ASSIGN(renderer.toCube_, passes::EnvironmentToCube::create(context));
  PRISM_TRY_ASSIGN(renderer.mips_, passes::MipChain::create(context));
  PRISM_TRY_ASSIGN(renderer.forward_, passes::ForwardPass::create(context));
  PRISM_TRY_ASSIGN(renderer.skybox_, passes::Skybox::create(context));
  PRISM_TRY_ASSIGN(renderer.tonemap_, passes::TonemapPass::create(context));
  return renderer;
}

Result<Frame> OfflineRenderer::render(Context& context, const scene::GpuScene& scene,
                                      const EnvironmentSource& environment,
                                      const FrameSettings& settings) const {
  graph::GraphResources resources(context);
  resources.enableTimestamps(true);
  return render(context, resources, scene, environment, settings);
}

Result<Frame> OfflineRenderer::render(Context& context, graph::GraphResources& resources,
                                      const scene::GpuScene& scene, const EnvironmentSource& environment,
                                      const FrameSettings& settings) const {
  vk::ContextState& state = vk::stateOf(context);
  graph::FrameGraph graph;
  std::optional<vk::Image> uploaded;  // outlive the graph's execution
  graph::Texture cube;
  switch (environment.kind) {
    case EnvironmentSource::Kind::Cube: {
      if (environment.cube == nullptr || environment.cube->size == 0)
        return Error{"frame: no environment cube"};
      const TextureDesc desc = TextureDesc::cube(graph::kRadianceFormat, environment.cube->size,
                                                 TextureDesc::fullMipCount(environment.cube->size));
      PRISM_TRY_ASSIGN(uploaded,
                       graph::createFloatTexture(state, desc, environment.cube->faces, "frame.environment"));
      cube = graph.importTexture("environment", graph::importRested(*uploaded, desc));
      break;
    }
    case EnvironmentSource::Kind::Image: {
      if (environment.image == nullptr) return Error{"frame: no environment image"};
      const ImageRgba32f& image = *environment.image;
      if (const std::string problem = passes::layoutProblem(environment.layout, image.width, image.height);
          !problem.empty())
        return Error{"frame: environment image: " + problem};
      const TextureDesc desc =
          TextureDesc::image2D(graph::kRadianceFormat, image.width, image.height,
                               TextureDesc::fullMipCount(std::max(image.width, image.height)));
      PRISM_TRY_ASSIGN(uploaded,
                       graph::createFloatTexture(state, desc, {&image, 1}, "frame.environment_image"));
      const graph::Texture source =
          mips_.add(graph, graph.importTexture("environment_image", graph::importRested(*uploaded, desc)));
      cube = toCube_.add(
          graph, source, environment.layout,
          graph.create("environment", TextureDesc::cube(graph::kRadianceFormat, environment.size,
                                                        TextureDesc::fullMipCount(environment.size))));
      break;
    }
    case EnvironmentSource::Kind::Capture: {
      passes::CaptureSettings capture;
      capture.probe = environment.probe;
      cube = capture_.add(
          graph, environment.captureScene ? environment.captureScene->view() : SceneView{}, capture,
          graph.create("environment", TextureDesc::cube(graph::kRadianceFormat, environment.size,
                                                        TextureDesc::fullMipCount(environment.size))));
      break;
    }
  }
  const ibl::ProbeResults probe = probe_.add(graph, cube, settings.probe);
  passes::ProbeLighting lighting = probe.lighting;
  if (settings.localProbes) lighting.local = settings.localProbes(graph);

  PRISM_TRY_ASSIGN(const vk::Image output, createOutput(state, settings));
  graph::ImportedTexture outputImport;
  outputImport.image = output.get();
  outputImport.desc = TextureDesc::image2D(output.desc().format, settings.width, settings.height);
  outputImport.usage = output.desc().usage;
  if (settings.linearOutput) {
    outputImport = graph::importRested(output, outputImport.desc);
  } else {
    outputImport.hasExit = true;  // from UNDEFINED to readable
    outputImport.exit = {graph::kSampledRest.layout, graph::kSampledRest.stage, graph::kSampledRest.access};
  }
  // The sky from the specular chain: level 0 is the environment, higher levels blur it
  // (lod = roughness x last level), and the environment's own memory is free once the
  // chain is built.
  passes::addLitView(graph, {forward_, skybox_, tonemap_}, scene.view(), lighting,
                     {settings.forward, settings.skyboxLod, settings.skyboxSun, settings.tonemap},
                     graph.importTexture("output", outputImport));

  PRISM_TRY(graph.compile(resources));
  PRISM_TRY(graph::executeOneShot(state, graph, resources, "frame"));
  Frame frame;
  if (auto timings = resources.passTimings()) frame.passTimes = std::move(*timings);
  frame.peakTransientBytes = graph.compiled().peakTransientBytes;
  frame.unaliasedTransientBytes = graph.compiled().unaliasedTransientBytes;
  PRISM_TRY_ASSIGN(frame.image, readOutput(state, output, settings));
  return frame;
}

}  // namespace prism::render
