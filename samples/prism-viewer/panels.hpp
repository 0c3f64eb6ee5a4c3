// The viewer's panels other than the frame graph's: material, environment, debug views
// and live probes, plus the probes' influence boxes drawn over the picture. Each returns
// what the viewer loop must do about a change it cannot apply in place.
#pragma once

#include <span>

#include "frame_renderer.hpp"
#include "prism/ibl/probe_set.hpp"
#include "prism/math/view_camera.hpp"
#include "viewer_scene.hpp"

// Edits the selected material in place (the scene repacks it next frame).
void drawMaterialPanel(ViewerScene& scene, int& selected);

struct EnvironmentRequest {
  bool rebake = false;  // the rotation (once released) or the sun changed
};
struct EnvironmentState {
  float rotationDegrees = 0.0f;
  bool sunExtracted = false;
  std::string sunProblem;  // why extraction failed, shown
};
EnvironmentRequest drawEnvironmentPanel(ViewSettings& settings, EnvironmentState& environment,
                                        const FrameRenderer& renderer);

void drawDebugPanel(ViewSettings& settings, uint32_t specularLevels, Overlays& overlays);

struct ProbeControls {
  bool frozen = false;   // no probe work: every probe keeps its version
  float budget = 4.0f;   // ms of GPU a frame (work items a frame with --deterministic)
};
void drawProbePanel(prism::ibl::ProbeSet* probes, ProbeControls& controls, bool& blended, bool deterministic);

struct ViewRequest {
  bool openCamera = false;  // the scene camera `camera` was chosen
  bool frameScene = false;
  bool vsyncChanged = false;  // remake the swapchain
};
ViewRequest drawViewPanel(const std::vector<prism::scene::Camera>& cameras, int& camera, bool& vsync);

// Tangent frames at up to `most` of the scene's vertices, spread over its draws: the
// tangent red, the bitangent (w (N x T)) green, the normal blue, each `length` long.
void drawTangentFrames(const prism::scene::Scene& scene, std::span<const prism::Draw> draws,
                       const prism::math::ViewCamera& camera, VkExtent2D extent, float length, uint32_t most);

// The influence boxes of `probes`, as lines over the picture.
void drawInfluenceBoxes(const prism::ibl::ProbeSet& probes, const prism::math::ViewCamera& camera,
                        VkExtent2D extent);
