// prism-viewer's command line: what to show, and the automation that drives it from tests
// and scripts (--frames, --screenshot, --resize-at, --minimize-at, --deterministic).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "prism/result.hpp"
#include "view_settings.hpp"

// A keyframe of --camera-path: where the eye is and what it looks at, from `frame` on
// (linear between keyframes).
struct CameraKey {
  uint64_t frame = 0;
  glm::vec3 eye{0.0f}, target{0.0f};
};

struct ViewerOptions {
  std::string scene = "default";
  std::optional<std::filesystem::path> env;
  std::optional<std::filesystem::path> assetRoot;
  float environmentRotation = 0.0f;  // degrees about +Y
  bool extractSun = false;
  uint32_t width = 1280, height = 720;
  uint32_t cubeSize = 256;
  uint32_t framesInFlight = 2;
  bool vsync = true;
  bool validation = false;
  bool ui = true;
  bool graphPanel = true;  // the frame-graph panel open at start
  bool deterministic = false;
  std::string device;
  std::string camera;  // a glTF camera by name
  uint64_t frames = 0;  // 0: until the window closes
  std::optional<std::filesystem::path> screenshot;
  float orbitDegreesPerFrame = 0.0f;
  std::vector<CameraKey> cameraPath;
  std::optional<uint64_t> resizeAt;
  uint32_t resizeWidth = 0, resizeHeight = 0;
  std::optional<uint64_t> minimizeAt;
  uint32_t minimizedFrames = 5;  // how long --minimize-at keeps the window at 0 x 0
  bool printStats = false;       // frame times, UI shown and hidden (BENCHMARKS.md)
  ViewSettings view;             // the panels' starting values
  Overlays overlays;
};

extern const char* const kViewerUsage;

prism::Result<ViewerOptions> parseViewerOptions(int argc, char** argv);
// A --camera-path file: one keyframe a line, "FRAME EX EY EZ TX TY TZ"; '#' starts a comment.
prism::Result<std::vector<CameraKey>> loadCameraPath(const std::filesystem::path& path);
