#include "prism/render/probe_bake.hpp"

#include <glm/gtc/packing.hpp>

#include <chrono>
#include <cstring>
#include <optional>

#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/ibl/probe_passes.hpp"
#include "prism/image/cube_faces.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/environment_to_cube.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gltf_loader.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/try.hpp"
#include "vk/in_parallel.hpp"

namespace prism::bake {
namespace {

using graph::TextureDesc;
using Clock = std::chrono::steady_clock;

class Stopwatch {
 public:
  explicit Stopwatch(std::vector<Timing>& timings) : timings_(timings) {}
  void lap(const std::string& stage) {
    const auto now = Clock::now();
    timings_.push_back({stage, std::chrono::duration<double, std::milli>(now - last_).count()});
    last_ = now;
  }

 private:
  std::vector<Timing>& timings_;
  Clock::time_point last_ = Clock::now();
};

// Every pass a bake records, made at once: the source passes on a thread of their own
// while ProbePasses makes its two (a CPU device compiles every shader here; pipeline
// creation is thread-safe in Vulkan).
struct BakePasses {
  ibl::ProbePasses probe;
  passes::MipChain mips;
  passes::EnvironmentToCube toCube;
  passes::CubemapCapture capture;

  static Result<BakePasses> create(Context& context) {
    std::optional<Result<passes::CubemapCapture>> captureCreated;
    std::optional<Result<passes::MipChain>> mipsCreated;
    std::optional<Result<passes::EnvironmentToCube>> toCubeCreated;
    Result<ibl::ProbePasses> probeCreated = Error{"not created"};
    vk::inParallel(
        [&] {
          captureCreated = passes::CubemapCapture::create(context);
          mipsCreated = passes::MipChain::create(context);
          toCubeCreated = passes::EnvironmentToCube::create(context);
        },
        [&] { probeCreated = ibl::ProbePasses::create(context); });
    if (!probeCreated.ok()) return probeCreated.error();
    PRISM_TRY_ASSIGN(passes::MipChain mips, std::move(*mipsCreated));
    PRISM_TRY_ASSIGN(passes::EnvironmentToCube toCube, std::move(*toCubeCreated));
    PRISM_TRY_ASSIGN(passes::CubemapCapture capture, std::move(*captureCreated));
    return BakePasses{std::move(*probeCreated), std::move(mips), std::move(toCube), std::move(capture)};
  }
};

// What the bake prefilters, loaded and screened: a scene to capture, an environment image
// (on the GPU) or six faces; the cube's size.
struct BakeSource {
  uint32_t size = 0;
  std::optional<scene::GpuScene> scene;
  glm::vec3 probe{0.0f};  // where the scene is captured
  std::optional<vk::Image> image;
  TextureDesc imageDesc;
  std::optional<CubeRgba32f> faces;
};

Result<BakeSource> loadSource(Context& context, const Settings& settings,
                              passes::EnvironmentLayout imageLayout, Results& results) {
  vk::ContextState& state = vk::stateOf(context);
  BakeSource source;
  source.size = settings.size;
  if (settings.extractSun && settings.source != Source::Equirect)
    return Error{"the sun is taken out of an equirect environment image, not of a scene or faces"};
  switch (settings.source) {
    case Source::DefaultScene:
    case Source::GltfScene: {
      scene::Scene scene;
      if (settings.source == Source::DefaultScene) {
        scene = scene::defaultScene();
      } else {
        PRISM_TRY_ASSIGN(scene, scene::loadGltf(settings.input, {.allowedRoot = settings.assetRoot}));
      }
      source.probe = settings.probe.value_or(scene.probe);
      PRISM_TRY_ASSIGN(source.scene, scene::GpuScene::upload(context, scene));
      break;
    }
    case Source::Equirect:
    case Source::SphereMap: {
      PRISM_TRY_ASSIGN(ImageRgba32f image, loadImage(settings.input));
      PRISM_TRY_ASSIGN(const PixelRepairs repairs,
                       applyRadiancePolicy(image, settings.input.string(), settings.nonFinite));
      results.repairs += repairs.summary(settings.input.string());
      if (const std::string problem = passes::layoutProblem(imageLayout, image.width, image.height);
          !problem.empty())
        return Error{settings.input.string() + ": " + problem};
      if (settings.extractSun) {
        PRISM_TRY_ASSIGN(results.sun, extractSun(image, settings.input.string(), *settings.extractSun));
      }
      source.imageDesc = TextureDesc::image2D(graph::kRadianceFormat, image.width, image.height,
                                              TextureDesc::fullMipCount(std::max(image.width, image.height)));
      PRISM_TRY_ASSIGN(source.image,
                       graph::createFloatTexture(state, source.imageDesc, {&image, 1}, "bake.source"));
      break;
    }
    case Source::Faces: {
      PRISM_TRY_ASSIGN(source.faces, loadCubeFaces(settings.faces));
      for (int face = 0; face < 6; ++face) {
        const std::string name = settings.faces[face].string();
        PRISM_TRY_ASSIGN(const PixelRepairs repairs,
                         applyRadiancePolicy(source.faces->faces[face], name, settings.nonFinite));
        results.repairs += repairs.summary(name);
      }
      source.size = source.faces->size;
      break;
    }
  }
  return source;
}

}  // namespace

Result<Results> run(Context& context, const Settings& settings, void (*report)(const std::string&)) {
  // No callback: no progress lines (a null one once crashed the bake).
  const auto progress = [report](const std::string& line) {
    if (report != nullptr) report(line);
  };
  vk::ContextState& state = vk::stateOf(context);
  Results results;
  Stopwatch stopwatch(results.timings);

  progress("creating pipelines");
  PRISM_TRY_ASSIGN(const BakePasses passes, BakePasses::create(context));
  const ibl::ProbePasses& probePasses = passes.probe;
  const passes::MipChain& mips = passes.mips;
  const passes::EnvironmentToCube& toCube = passes.toCube;
  const passes::CubemapCapture& capture = passes.capture;
  stopwatch.lap("pipelines");

  progress("loading the source");
  const auto imageLayout = settings.source == Source::Equirect ? passes::EnvironmentLayout::Equirect
                                                               : passes::EnvironmentLayout::SphereMap;
  PRISM_TRY_ASSIGN(BakeSource loaded, loadSource(context, settings, imageLayout, results));
  const uint32_t size = loaded.size;
  std::optional<scene::GpuScene>& gpuScene = loaded.scene;
  std::optional<vk::Image>& sourceImage = loaded.image;
  const TextureDesc& sourceDesc = loaded.imageDesc;
  const glm::vec3 probe = loaded.probe;
  const std::optional<CubeRgba32f>& faces = loaded.faces;
  stopwatch.lap("source");

  const TextureDesc cubeDesc =
      TextureDesc::cube(graph::kRadianceFormat, size, TextureDesc::fullMipCount(size));
  const TextureDesc irradianceDesc = TextureDesc::cube(graph::kRadianceFormat, settings.irradianceSize);
  const std::span<const ImageRgba32f> faceImages =
      faces ? std::span<const ImageRgba32f>(faces->faces) : std::span<const ImageRgba32f>();
  PRISM_TRY_ASSIGN(vk::Image environmentImage,
                   graph::createFloatTexture(state, cubeDesc, faceImages, "bake.environment"));
  PRISM_TRY_ASSIGN(vk::Image specularImage, graph::createFloatTexture(state, cubeDesc, {}, "bake.specular"));
  PRISM_TRY_ASSIGN(vk::Image irradianceImage,
                   graph::createFloatTexture(state, irradianceDesc, {}, "bake.irradiance"));
  vk::ImageDesc lutDesc;
  lutDesc.format = ibl::ProbeTargets::kLutFormat;
  lutDesc.extent = {settings.lutSize, settings.lutSize, 1};
  lutDesc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  PRISM_TRY_ASSIGN(vk::Image lutImage, vk::createImage(state, lutDesc, "bake.brdf_lut"));
  vk::ImageDesc albedoDesc = lutDesc;
  albedoDesc.format = ibl::ProbeTargets::kAverageAlbedoFormat;
  albedoDesc.extent = {settings.lutSize, 1, 1};
  PRISM_TRY_ASSIGN(vk::Image albedoImage, vk::createImage(state, albedoDesc, "bake.brdf_lut.average_albedo"));
  PRISM_TRY_ASSIGN(
      vk::Buffer shBuffer,
      vk::createBuffer(
          state, {ibl::ProbeTargets::kShBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::Readback},
          "bake.sh9"));
  stopwatch.lap("allocation");

  progress("recording the frame graph");
  std::optional<graph::GraphResources> resources(std::in_place, context);
  resources->enableTimestamps(true);
  graph::FrameGraph graph;
  graph::Texture environment =
      graph.importTexture("environment", graph::importRested(environmentImage, cubeDesc));
  if (gpuScene) {
    passes::CaptureSettings captureSettings;
    captureSettings.probe = probe;
    environment = capture.add(graph, gpuScene->view(), captureSettings, environment);
  } else if (sourceImage) {
    graph::Texture source =
        mips.add(graph, graph.importTexture("source", graph::importRested(*sourceImage, sourceDesc)));
    environment = toCube.add(graph, source, imageLayout, environment);
  }
  ibl::ProbeTargets targets;
  targets.specular = graph.importTexture("specular", graph::importRested(specularImage, cubeDesc));
  targets.irradiance =
      graph.importTexture("irradiance", graph::importRested(irradianceImage, irradianceDesc));
  graph::ImportedBuffer shHost;
  shHost.buffer = shBuffer.get();
  shHost.desc = {ibl::ProbeTargets::kShBytes};
  shHost.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  shHost.hasExit = true;
  shHost.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
  targets.sh = graph.importBuffer("sh9", shHost);
  graph::ImportedTexture lutHost;
  lutHost.image = lutImage.get();
  lutHost.desc = TextureDesc::image2D(lutDesc.format, settings.lutSize, settings.lutSize);
  lutHost.usage = lutDesc.usage;
  lutHost.hasExit = true;  // from UNDEFINED to readable
  lutHost.exit = {graph::kSampledRest.layout, graph::kSampledRest.stage, graph::kSampledRest.access};
  graph::ImportedTexture albedoHost = lutHost;
  albedoHost.image = albedoImage.get();
  albedoHost.desc = TextureDesc::image2D(albedoDesc.format, settings.lutSize, 1);
  targets.brdfLut = graph.importTexture("brdf_lut", lutHost);
  targets.averageAlbedo = graph.importTexture("brdf_lut.average_albedo", albedoHost);
  ibl::ProbeSettings probeSettings = ibl::ProbeSettings::offline();
  if (settings.samples) {
    probeSettings.specular.samples = *settings.samples;
    probeSettings.specular.lobeOpening = 0.0f;
  }
  probeSettings.irradianceSize = settings.irradianceSize;
  probeSettings.lutSize = settings.lutSize;
  probeSettings.environmentMips = false;  // the bake keeps mip 0 of the environment
  probePasses.add(graph, environment, probeSettings, targets);
  PRISM_TRY(graph.compile(*resources));

  progress("running " + std::to_string(graph.compiled().passes.size()) + " passes");
  PRISM_TRY(graph::executeOneShot(state, graph, *resources, "prism-bake"));
  stopwatch.lap("gpu");
  PRISM_TRY_ASSIGN(const std::vector<graph::PassTiming> passTimes, resources->passTimings());
  // The transients (the tile tree, mip chains) go before the results are read back.
  resources.reset();
  sourceImage.reset();
  for (const graph::PassTiming& timing : passTimes)
    results.gpuPasses.push_back({timing.pass, timing.milliseconds});

  progress("reading results back");
  PRISM_TRY_ASSIGN(results.environment, graph::readFloatCube(state, environmentImage, 0));
  for (uint32_t level = 0; level < cubeDesc.mipLevels; ++level) {
    PRISM_TRY_ASSIGN(CubeRgba32f cube, graph::readFloatCube(state, specularImage, level));
    results.specular.push_back(std::move(cube));
  }
  PRISM_TRY_ASSIGN(results.irradiance, graph::readFloatCube(state, irradianceImage, 0));
  float coefficients[36];
  std::memcpy(coefficients, shBuffer.mapped(), sizeof(coefficients));
  for (int i = 0; i < 9; ++i) {
    results.sh.coefficients[i] = {coefficients[4 * i], coefficients[4 * i + 1], coefficients[4 * i + 2]};
  }
  PRISM_TRY_ASSIGN(const std::vector<std::byte> lutBytes,
                   vk::readImage(state, lutImage, 0, 0, graph::kSampledRest));
  results.brdfLut = ImageRgba32f::filled(settings.lutSize, settings.lutSize, 0, 0, 0, 1);
  std::vector<uint16_t> halves(size_t(settings.lutSize) * settings.lutSize * 2);
  std::memcpy(halves.data(), lutBytes.data(), halves.size() * 2);
  PRISM_TRY_ASSIGN(const std::vector<std::byte> albedoBytes,
                   vk::readImage(state, albedoImage, 0, 0, graph::kSampledRest));
  std::vector<float> averageAlbedo(settings.lutSize);
  std::memcpy(averageAlbedo.data(), albedoBytes.data(), averageAlbedo.size() * sizeof(float));
  for (size_t i = 0; i < halves.size() / 2; ++i) {
    results.brdfLut.pixels[i * 4] = glm::unpackHalf1x16(halves[i * 2]);
    results.brdfLut.pixels[i * 4 + 1] = glm::unpackHalf1x16(halves[i * 2 + 1]);
    results.brdfLut.pixels[i * 4 + 2] = averageAlbedo[i / settings.lutSize];  // the row's E_avg
  }
  results.peakDeviceBytes = context.deviceBytesReserved();
  stopwatch.lap("readback");
  return results;
}

}  // namespace prism::bake
