// Six-view capture: renders a scene from a probe into mip 0 of an RGBA32F cube (with a
// D32 depth cube of its own), 90-degree views per math/capture_camera.hpp, in one
// layered pass or six per-face passes (see CaptureMode). Sampling
// the result with texture(samplerCube, d) returns what the scene shows in direction d.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <string>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/passes/scene_view.hpp"

namespace prism::passes {

enum class CaptureSky : uint32_t {
  Color = 0,      // skyColor behind the scene
  Direction = 1,  // the view direction itself (orientation checks)
};

enum class CaptureMode : uint32_t {
  PerFace = 0,    // six passes, one face each
  Layered = 1,    // one pass: six instances, instance i writes layer i (gl_Layer)
  Multiview = 2,  // one pass with VK multiview (view i -> layer i)
};

struct CaptureSettings {
  glm::vec3 probe{0.0f};
  float near = 0.05f;
  float far = 100.0f;
  // Layered and per-face give identical images (tested). Multiview is spec-correct but
  // on lavapipe 22.3 (Mesa 22.3.6) with dynamic rendering it draws every view into
  // layer 0 and clears only layer 0 (seen in this project's tests), so it is not the
  // default and not what CI checks.
  CaptureMode mode = CaptureMode::Layered;
  CaptureSky sky = CaptureSky::Color;
  glm::vec4 skyColor{0.0f, 0.0f, 0.0f, 1.0f};
};

class CubemapCapture {
 public:
  static constexpr VkFormat kColorFormat = graph::kRadianceFormat;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  static Result<CubemapCapture> create(Context& context);

  // A view with no draws captures the sky only. Returns the cube's new version. The pass
  // object and what the scene view points at must outlive the graph's execution.
  graph::Texture add(graph::FrameGraph& graph, const SceneView& scene, const CaptureSettings& settings,
                     graph::Texture cube) const;
  // Face `face` (0..5 = +X..-Z) alone, as one pass "capture.face<face>" (settings.mode is
  // not used): a time-sliced probe update captures one face a work item.
  graph::Texture addFace(graph::FrameGraph& graph, const SceneView& scene, const CaptureSettings& settings,
                         graph::Texture cube, uint32_t face) const;

 private:
  graph::Texture addFace(graph::FrameGraph& graph, const SceneView& scene, const CaptureSettings& settings,
                         graph::Texture cube, uint32_t face, const std::string& problem) const;
  void record(VkCommandBuffer commands, const SceneView& scene, const CaptureSettings& settings,
              uint32_t faceBase) const;

  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
