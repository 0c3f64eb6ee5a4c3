// prism-render: one frame of a scene lit by a probe, headless: the probe from an
// environment image, from a capture of the scene itself, or (by default) from the built-in
// room; then the forward pass, the skybox and the tonemap, written to an EXR or PNG file.
// With --tonemap none and an .exr output the file holds linear radiance x exposure.
#include <glm/trigonometric.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "cli_args.hpp"
#include "guarded_main.hpp"
#include "interrupts.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/math/tonemap.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/try.hpp"
#include "scene_choice.hpp"

namespace {

namespace fs = std::filesystem;
using namespace prism;

constexpr const char* kUsage =
    "usage: prism-render [--scene default|classic|detail|techniques|FILE.gltf|FILE.glb]\n"
    "                    [--env FILE [--layout equirect|sphere] | --probe-from-scene X,Y,Z]\n"
    "                    [--camera NAME | --look-from X,Y,Z --look-at X,Y,Z [--fov DEG]]\n"
    "                    [--size WxH] [--exposure EV] [--tonemap none|aces|reinhard|neutral]\n"
    "                    [--diffuse sh9|cube] [--cube-size N] [--skybox-lod L] [--msaa 1|4]\n"
    "                    [--no-multiscatter] [--non-finite error|zero] [--extract-sun]\n"
    "                    [--asset-root DIR]\n"
    "                    [--box MINX,MINY,MINZ MAXX,MAXY,MAXZ] [--device NAME] [--validation]\n"
    "                    --out FILE.exr|FILE.png\n"
    "  --scene default is the showcase (spheres: gold and red plastic over roughness, mirror,\n"
    "  glass, water, diamond, dispersive glass); classic is the textbook local model (Phong,\n"
    "  reflection, refraction, refraction mixed with white); detail shows bump, normal map,\n"
    "  tessellated and vertex displacement, parallax occlusion and relief mapping from one\n"
    "  height map; techniques is one panel per texture technique on a 5 x 4 grid (render it\n"
    "  at 5:4). Without --env or --probe-from-scene the probe is the built-in room's, captured\n"
    "  at its centre. The camera is the scene's first (or --camera NAME), else one looking at\n"
    "  the scene's centre.\n"
    "  Defaults: 1280x720, 0 EV, aces, sh9, cube 256, no MSAA. --box: parallax-correct the\n"
    "  probe lookups for a probe inside that box. --env texels: negative radiance is clamped\n"
    "  to 0 (counted); NaN or infinity is an error unless --non-finite zero replaces them with\n"
    "  0. --extract-sun: the --env's sun lights the scene as a directional light of its angular\n"
    "  size, the probe is the rest of the environment (prism-bake --extract-sun). glTF uris must stay inside "
    "the glTF's folder, or inside --asset-root DIR. Exit code 0\n"
    "  only on success; on failure no output file is left.\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "prism-render: %s\n", message.c_str());
  return 1;
}

struct Options {
  std::string scene = "default";
  std::optional<fs::path> env;
  passes::EnvironmentLayout layout = passes::EnvironmentLayout::Equirect;
  std::optional<glm::vec3> probeFromScene;
  NonFinitePixels nonFinite = NonFinitePixels::Error;
  std::optional<fs::path> assetRoot;
  std::string camera;
  std::optional<glm::vec3> lookFrom, lookAt;
  float fovDegrees = 45.0f;
  uint32_t width = 1280, height = 720;
  uint32_t cubeSize = 256;
  render::FrameSettings frame;
  fs::path out;
  std::string device;
  bool validation = false;
  bool extractSun = false;
};

Result<Options> parse(int argc, char** argv) {
  Options o;
  o.frame.tonemap.mapping = math::Tonemap::Aces;
  cli::Flags flags({"--help", "-h", "--validation", "--no-multiscatter", "--extract-sun"},
                   {"--scene",      "--env",        "--layout",     "--probe-from-scene",
                    "--camera",     "--look-from",  "--look-at",    "--fov",
                    "--size",       "--exposure",   "--tonemap",    "--diffuse",
                    "--cube-size",  "--msaa",       "--skybox-lod", "--box",
                    "--asset-root", "--non-finite", "--out",        "--device"});
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    PRISM_TRY(flags.accept(argc, argv, i));
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (flag == "--validation") {
      o.validation = true;
      continue;
    }
    if (flag == "--extract-sun") {
      o.extractSun = true;
      continue;
    }
    if (flag == "--no-multiscatter") {
      o.frame.forward.multiScatter = false;
      continue;
    }
    const char* value = argv[++i];
    if (flag == "--scene") {
      o.scene = value;
    } else if (flag == "--env") {
      o.env = fs::path(value);
    } else if (flag == "--layout") {
      const std::string layout = value;
      if (layout != "equirect" && layout != "sphere")
        return Error{"--layout " + layout + ": expected equirect or sphere"};
      o.layout =
          layout == "sphere" ? passes::EnvironmentLayout::SphereMap : passes::EnvironmentLayout::Equirect;
    } else if (flag == "--probe-from-scene") {
      PRISM_TRY_ASSIGN(o.probeFromScene, cli::vector3(flag, value));
    } else if (flag == "--camera") {
      o.camera = value;
    } else if (flag == "--look-from") {
      PRISM_TRY_ASSIGN(o.lookFrom, cli::vector3(flag, value));
    } else if (flag == "--look-at") {
      PRISM_TRY_ASSIGN(o.lookAt, cli::vector3(flag, value));
    } else if (flag == "--fov") {
      PRISM_TRY_ASSIGN(o.fovDegrees, cli::number(flag, value, 1.0f, 170.0f));
    } else if (flag == "--size") {
      PRISM_TRY_ASSIGN(const auto size, cli::extent(flag, value, 16384));
      o.width = size.first;
      o.height = size.second;
    } else if (flag == "--exposure") {
      PRISM_TRY_ASSIGN(o.frame.tonemap.exposure, cli::number(flag, value, -64.0f, 64.0f));
    } else if (flag == "--tonemap") {
      const auto mapping = math::tonemapFromName(value);
      if (!mapping)
        return Error{std::string("--tonemap ") + value + ": expected none, aces, reinhard or neutral"};
      o.frame.tonemap.mapping = *mapping;
    } else if (flag == "--diffuse") {
      const std::string diffuse = value;
      if (diffuse != "sh9" && diffuse != "cube")
        return Error{"--diffuse " + diffuse + ": expected sh9 or cube"};
      o.frame.forward.diffuse =
          diffuse == "cube" ? passes::DiffuseSource::IrradianceCube : passes::DiffuseSource::Sh9;
    } else if (flag == "--cube-size") {
      PRISM_TRY_ASSIGN(o.cubeSize, cli::wholeNumber(flag, value, 4, 4096));
    } else if (flag == "--msaa") {
      const std::string samples = value;
      if (samples != "1" && samples != "4") return Error{"--msaa " + samples + ": expected 1 or 4"};
      o.frame.forward.samples = samples == "4" ? 4 : 1;
    } else if (flag == "--skybox-lod") {
      PRISM_TRY_ASSIGN(o.frame.skyboxLod, cli::number(flag, value, 0.0f, 16.0f));
    } else if (flag == "--box") {
      if (i + 1 >= argc) return Error{"--box needs two corners MIN MAX (see --help)"};
      PRISM_TRY_ASSIGN(o.frame.forward.boxMin, cli::vector3(flag, value));
      PRISM_TRY_ASSIGN(o.frame.forward.boxMax, cli::vector3(flag, argv[++i]));
      if (!glm::all(glm::lessThan(o.frame.forward.boxMin, o.frame.forward.boxMax)))
        return Error{"--box: the first corner must be below the second on every axis"};
      o.frame.forward.boxProjection = true;
    } else if (flag == "--asset-root") {
      o.assetRoot = fs::path(value);
    } else if (flag == "--non-finite") {
      PRISM_TRY_ASSIGN(o.nonFinite, cli::nonFinitePolicy(flag, value));
    } else if (flag == "--out") {
      o.out = value;
    } else if (flag == "--device") {
      o.device = value;
    }
  }
  if (o.out.empty()) return Error{"--out FILE.exr|FILE.png is required (see --help)"};
  const std::string extension = o.out.extension().string();
  if (extension != ".exr" && extension != ".png")
    return Error{"--out " + o.out.string() + ": expected a .exr or .png file"};
  if (const std::string problem = outputFileProblem(o.out); !problem.empty())
    return Error{"--out " + o.out.string() + ": " + problem};  // before the work, not after it
  PRISM_TRY(flags.exclusive("--env", "--probe-from-scene", "are two probes: pick one"));
  if (o.lookFrom.has_value() != o.lookAt.has_value()) return Error{"--look-from and --look-at go together"};
  PRISM_TRY(flags.exclusive("--camera", "--look-from", "are two cameras: pick one"));
  if (flags.given("--fov") && !o.lookFrom) return Error{"--fov goes with --look-from and --look-at"};
  PRISM_TRY(flags.needs("--layout", "--env", "it says how the environment image is laid out"));
  if (o.extractSun && (!o.env || o.layout != passes::EnvironmentLayout::Equirect))
    return Error{"--extract-sun goes with an equirect --env: the sun is found in its texels"};
  PRISM_TRY(flags.needs("--non-finite", "--env",
                        "it says what the environment image's NaN and infinite texels do"));
  if (flags.given("--asset-root") && !cli::isGltfScene(o.scene))
    return Error{"--asset-root goes with a glTF --scene: the built-in scenes read no files"};
  if (o.lookFrom && glm::all(glm::equal(*o.lookFrom, *o.lookAt)))
    return Error{"--look-from and --look-at are the same point"};
  if (o.frame.tonemap.mapping == math::Tonemap::None && extension == ".png")
    return Error{"--tonemap none writes linear radiance: use an .exr output"};
  o.frame.width = o.width;
  o.frame.height = o.height;
  o.frame.linearOutput = o.frame.tonemap.mapping == math::Tonemap::None;
  return o;
}

Result<math::ViewCamera> chooseCamera(const Options& o, const scene::Scene& scene) {
  const float aspect = float(o.width) / float(o.height);
  if (o.lookFrom) {
    const float distance = glm::length(*o.lookAt - *o.lookFrom);
    return math::lookAtCamera(*o.lookFrom, *o.lookAt, glm::radians(o.fovDegrees), aspect,
                              std::max(1e-3f, distance * 1e-3f), distance * 100.0f);
  }
  if (!o.camera.empty()) {
    for (const scene::Camera& camera : scene.cameras) {
      if (camera.name == o.camera) return camera.viewCamera(aspect);
    }
    std::string names;
    for (const scene::Camera& camera : scene.cameras) names += (names.empty() ? "" : ", ") + camera.name;
    return Error{"--camera " + o.camera + ": the scene has no such camera (" +
                 (names.empty() ? std::string("it has none") : "it has " + names) + ")"};
  }
  return cli::openingCamera(scene, aspect);
}

Status run(Options& o, const std::atomic<int>& interrupted) {
  PRISM_TRY_ASSIGN(scene::Scene scene, cli::loadScene(o.scene, o.assetRoot));
  PRISM_TRY_ASSIGN(o.frame.forward.camera, chooseCamera(o, scene));
  o.frame.forward.probe = o.probeFromScene.value_or(scene.probe);

  PRISM_TRY_ASSIGN(Context context,
                   Context::createHeadless({.validation = o.validation, .device = o.device}));
  std::fprintf(stderr, "prism-render: device %s\n", context.deviceInfo().name.c_str());
  PRISM_TRY_ASSIGN(const render::OfflineRenderer renderer, render::OfflineRenderer::create(context));

  std::optional<ImageRgba32f> image;
  if (o.env) {
    PRISM_TRY_ASSIGN(image, loadImage(*o.env));
    PRISM_TRY_ASSIGN(const PixelRepairs repairs, applyRadiancePolicy(*image, o.env->string(), o.nonFinite));
    cli::printWarnings("prism-render", repairs.summary(o.env->string()));
    if (const std::string problem = passes::layoutProblem(o.layout, image->width, image->height);
        !problem.empty())
      return Error{o.env->string() + ": " + problem};
    if (o.extractSun) {
      PRISM_TRY_ASSIGN(const SunLight sun, extractSun(*image, o.env->string()));
      scene.lights.push_back(lightFromSun(sun));
      o.frame.skyboxSun = sun;
    }
  }
  PRISM_TRY_ASSIGN(const scene::GpuScene gpuScene, scene::GpuScene::upload(context, scene));

  render::EnvironmentSource environment;
  environment.size = o.cubeSize;
  std::optional<scene::GpuScene> room;
  if (image) {
    environment.kind = render::EnvironmentSource::Kind::Image;
    environment.image = &*image;
    environment.layout = o.layout;
  } else if (o.probeFromScene) {
    environment = render::EnvironmentSource::capture(gpuScene, *o.probeFromScene, o.cubeSize);
  } else {
    const scene::Scene defaultRoom = scene::defaultScene();
    PRISM_TRY_ASSIGN(room, scene::GpuScene::upload(context, defaultRoom));
    environment = render::EnvironmentSource::capture(*room, defaultRoom.probe, o.cubeSize);
  }

  PRISM_TRY_ASSIGN(const render::Frame frame, renderer.render(context, gpuScene, environment, o.frame));
  if (interrupted != 0)
    return Error{cli::interruption(interrupted) + " before writing " + o.out.string() + ": nothing written"};
  const ValidationReport report = context.validationReport();
  for (const std::string& message : report.messages) std::fprintf(stderr, "%s\n", message.c_str());
  if (report.errors + report.warnings > 0) return Error{"validation reported problems; nothing written"};
  double total = 0.0;
  for (const graph::PassTiming& pass : frame.passTimes) total += pass.milliseconds;
  std::fprintf(
      stderr,
      "prism-render: %zu passes, %.1f ms on the device; transient memory %.1f MiB (%.1f MiB unaliased)\n",
      frame.passTimes.size(), total, double(frame.peakTransientBytes) / (1 << 20),
      double(frame.unaliasedTransientBytes) / (1 << 20));
  if (o.out.extension() == ".png") return writePng(o.out, frame.image);
  return writeExr(o.out, frame.image, ExrPixelType::Float);
}

}  // namespace

namespace {
int toolMain(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  auto options = parse(argc, argv);
  if (!options) return fail(options.error().message);
  // An interrupt or a file-size limit during the write fails it (the temporary removed).
  if (const Status status = run(*options, cli::catchInterrupts()); !status)
    return fail(status.error().message);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "prism-render: wrote %s in %.0f ms\n", options->out.string().c_str(), ms);
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return prism::cli::guardedMain("prism-render", argc, argv, toolMain); }
