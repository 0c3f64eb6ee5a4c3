#include "viewer_options.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_args.hpp"
#include "prism/image.hpp"
#include "prism/math/tonemap.hpp"
#include "prism/try.hpp"
#include "scene_choice.hpp"

using prism::Error;
using prism::Result;

const char* const kViewerUsage =
    "usage: prism-viewer [--scene default|classic|detail|techniques|FILE.gltf|FILE.glb]\n"
    "                    [--env FILE [--env-rotation DEG] [--extract-sun]]\n"
    "                    [--asset-root DIR] [--camera NAME] [--size WxH] [--cube-size N]\n"
    "                    [--frames-in-flight 2|3] [--no-vsync] [--no-ui] [--no-graph-panel]\n"
    "                    [--device NAME] [--validation]\n"
    "                    [--frames N] [--screenshot FILE.png] [--orbit DEG_PER_FRAME | --camera-path FILE]\n"
    "                    [--resize-at FRAME WxH] [--minimize-at FRAME] [--deterministic] [--stats]\n"
    "                    [--no-local-probes] [--exposure EV] [--tonemap none|aces|reinhard|neutral] [--diffuse sh9|cube]\n"
    "                    [--view shaded|specular-cross|irradiance-cross] [--cross-level L]\n"
    "                    [--debug-view none|normals|tangents|uvs|mip-level|diffuse-light]\n"
    "                    [--tangent-frames] [--influence-boxes]\n"
    "  An interactive viewer: the scene lit by a probe of --env (an equirect .hdr/.exr) or, without\n"
    "  it, of the built-in room captured at its centre (as prism-render). --scene default is that\n"
    "  room with an orbiting sphere, lit by four live probes re-captured as it moves; classic,\n"
    "  detail and techniques are prism-render's. Drop a .gltf/.glb or .hdr/.exr onto the window\n"
    "  to open it.\n"
    "  Mouse: left drag orbits, middle drag (or shift + left) pans, wheel zooms, right drag looks\n"
    "  around while W A S D (Q E down/up) fly. F frames the scene, C cycles the scene's cameras,\n"
    "  H hides the UI, Esc quits.\n"
    "  Automation: --frames N quits after N frames (exit 0 only if, with --validation, no\n"
    "  validation message appeared); --screenshot writes the last frame's swapchain image;\n"
    "  --resize-at resizes the window at a frame; --minimize-at iconifies it (0 x 0) for 5 frames,\n"
    "  then restores it; --deterministic makes animation, probe scheduling and the numbers the UI\n"
    "  shows follow the frame index, not the clock; --stats (with --frames) shows and hides\n"
    "  the UI in alternating blocks of 10 frames and prints the mean frame time of each, wall\n"
    "  and GPU, the UI pass's GPU time and every pass's.\n"
    "  --camera-path: a keyframe a line, \"FRAME EX EY EZ TX TY TZ\" (eye and target).\n";

Result<std::vector<CameraKey>> loadCameraPath(const std::filesystem::path& path) {
  PRISM_TRY_ASSIGN(const std::vector<uint8_t> bytes, prism::readInputFile(path));  // a FIFO once blocked it
  std::istringstream file(std::string(bytes.begin(), bytes.end()));
  std::vector<CameraKey> keys;
  std::string line;
  for (uint32_t number = 1; std::getline(file, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    CameraKey key;
    std::string rest;
    if (!(fields >> key.frame >> key.eye.x >> key.eye.y >> key.eye.z >> key.target.x >> key.target.y >>
          key.target.z) ||
        (fields >> rest))
      return Error{path.string() + ":" + std::to_string(number) +
                   ": expected FRAME EX EY EZ TX TY TZ (seven numbers)"};
    if (!keys.empty() && key.frame <= keys.back().frame)
      return Error{path.string() + ":" + std::to_string(number) + ": frames must increase"};
    if (key.eye == key.target)
      return Error{path.string() + ":" + std::to_string(number) + ": the eye is the target"};
    keys.push_back(key);
  }
  if (keys.empty()) return Error{path.string() + ": the camera path has no keyframe"};
  return keys;
}

namespace {

// The index of `value` in `names`, or an error listing them.
Result<uint32_t> pick(const std::string& flag, const char* value, std::initializer_list<const char*> names) {
  std::string expected;
  uint32_t index = 0;
  for (const char* name : names) {
    if (std::string(value) == name) return index;
    expected += (index++ == 0 ? "" : ", ") + std::string(name);
  }
  return Error{flag + " " + value + ": expected one of " + expected};
}

}  // namespace

Result<ViewerOptions> parseViewerOptions(int argc, char** argv) {
  ViewerOptions o;
  prism::cli::Flags flags(
      {"--help", "-h", "--validation", "--extract-sun", "--no-local-probes", "--tangent-frames", "--influence-boxes", "--no-vsync", "--no-ui", "--no-graph-panel", "--deterministic", "--stats"},
      {"--scene", "--env", "--env-rotation", "--asset-root", "--camera", "--size", "--cube-size", "--frames-in-flight", "--device",
       "--frames", "--screenshot", "--orbit", "--camera-path", "--resize-at", "--minimize-at",
       "--exposure", "--tonemap", "--diffuse", "--view", "--cross-level", "--debug-view"});
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    PRISM_TRY(flags.accept(argc, argv, i));
    if (flag == "--help" || flag == "-h") {
      std::fputs(kViewerUsage, stdout);
      std::exit(0);
    }
    if (flag == "--validation") o.validation = true;
    if (flag == "--extract-sun") o.extractSun = true;
    if (flag == "--no-local-probes") o.view.localProbes = false;
    if (flag == "--tangent-frames") o.overlays.tangentFrames = true;
    if (flag == "--influence-boxes") o.overlays.influenceBoxes = true;
    if (flag == "--no-vsync") o.vsync = false;
    if (flag == "--no-ui") o.ui = false;
    if (flag == "--no-graph-panel") o.graphPanel = false;
    if (flag == "--deterministic") o.deterministic = true;
    if (flag == "--stats") o.printStats = true;
    if (!flags.takesValue(flag)) continue;
    const char* value = argv[++i];
    if (flag == "--scene") {
      o.scene = value;
    } else if (flag == "--env") {
      o.env = value;
    } else if (flag == "--env-rotation") {
      PRISM_TRY_ASSIGN(o.environmentRotation, prism::cli::number(flag, value, -360.0f, 360.0f));
    } else if (flag == "--asset-root") {
      o.assetRoot = value;
    } else if (flag == "--camera") {
      o.camera = value;
    } else if (flag == "--size") {
      PRISM_TRY_ASSIGN(const auto size, prism::cli::extent(flag, value, 8192));
      o.width = size.first, o.height = size.second;
    } else if (flag == "--cube-size") {
      PRISM_TRY_ASSIGN(o.cubeSize, prism::cli::wholeNumber(flag, value, 4, 4096));
    } else if (flag == "--frames-in-flight") {
      PRISM_TRY_ASSIGN(o.framesInFlight, prism::cli::wholeNumber(flag, value, 2, 3));
    } else if (flag == "--device") {
      o.device = value;
    } else if (flag == "--frames") {
      PRISM_TRY_ASSIGN(o.frames, prism::cli::wholeNumber(flag, value, 1, 1000000));
    } else if (flag == "--screenshot") {
      o.screenshot = value;
      if (o.screenshot->extension() != ".png") return Error{"--screenshot " + std::string(value) + ": expected a .png file"};
      if (const std::string problem = prism::outputFileProblem(*o.screenshot); !problem.empty())
        return Error{"--screenshot " + std::string(value) + ": " + problem};
    } else if (flag == "--orbit") {
      PRISM_TRY_ASSIGN(o.orbitDegreesPerFrame, prism::cli::number(flag, value, -90.0f, 90.0f));
    } else if (flag == "--camera-path") {
      PRISM_TRY_ASSIGN(o.cameraPath, loadCameraPath(value));
    } else if (flag == "--resize-at") {
      PRISM_TRY_ASSIGN(o.resizeAt, prism::cli::wholeNumber(flag, value, 1, 1000000));
      if (i + 1 >= argc) return Error{"--resize-at needs a frame and a size WxH"};
      PRISM_TRY_ASSIGN(const auto size, prism::cli::extent(flag, argv[++i], 8192));
      o.resizeWidth = size.first, o.resizeHeight = size.second;
    } else if (flag == "--minimize-at") {
      PRISM_TRY_ASSIGN(o.minimizeAt, prism::cli::wholeNumber(flag, value, 1, 1000000));
    } else if (flag == "--exposure") {
      PRISM_TRY_ASSIGN(o.view.tonemap.exposure, prism::cli::number(flag, value, -64.0f, 64.0f));
    } else if (flag == "--tonemap") {
      const auto mapping = prism::math::tonemapFromName(value);
      if (!mapping) return Error{std::string("--tonemap ") + value + ": expected none, aces, reinhard or neutral"};
      o.view.tonemap.mapping = *mapping;
    } else if (flag == "--diffuse") {
      PRISM_TRY_ASSIGN(const uint32_t diffuse, pick(flag, value, {"sh9", "cube"}));
      o.view.diffuse = prism::passes::DiffuseSource(diffuse);
    } else if (flag == "--view") {
      PRISM_TRY_ASSIGN(const uint32_t mode, pick(flag, value, {"shaded", "specular-cross", "irradiance-cross"}));
      o.view.mode = ViewMode(mode);
    } else if (flag == "--cross-level") {
      PRISM_TRY_ASSIGN(o.view.crossLevel, prism::cli::wholeNumber(flag, value, 0, 15));
    } else if (flag == "--debug-view") {
      PRISM_TRY_ASSIGN(const uint32_t view,
                       pick(flag, value, {"none", "normals", "tangents", "uvs", "mip-level", "diffuse-light"}));
      o.view.debugView = prism::passes::ForwardDebugView(view);
    }
  }
  PRISM_TRY(flags.needs("--cross-level", "--view", "it is the specular chain's level a cross shows"));
  if ((o.overlays.tangentFrames || o.overlays.influenceBoxes) && !o.ui)
    return Error{"--tangent-frames and --influence-boxes are drawn with the UI: drop --no-ui"};
  PRISM_TRY(flags.needs("--env-rotation", "--env", "it turns the environment image"));
  PRISM_TRY(flags.needs("--extract-sun", "--env", "the sun is found in the environment image's texels"));
  PRISM_TRY(flags.exclusive("--orbit", "--camera-path", "both move the camera: pick one"));
  PRISM_TRY(flags.exclusive("--camera", "--camera-path", "both place the camera: pick one"));
  if (o.screenshot && o.frames == 0) return Error{"--screenshot needs --frames N: it is the last frame's image"};
  if (o.printStats && o.frames == 0) return Error{"--stats needs --frames N: it measures over them"};
  if (flags.given("--asset-root") && !prism::cli::isGltfScene(o.scene))
    return Error{"--asset-root goes with a glTF --scene: the built-in scenes read no files"};
  return o;
}
