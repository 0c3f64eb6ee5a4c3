// One viewer frame on Prism's public passes, declared into the frame's graph: the global
// probe (baked once into persistent textures when the environment changes, then only
// read), the live probes' work, forward + skybox + blended + tonemap into an RGBA8 display
// image, and its blit onto the swapchain image ("viewer.present"). The debug views swap
// the shading for a forward debug view, or the scene for a cross of the probe's cubes.
#pragma once

#include <memory>
#include <optional>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/graph/uploaded_texture.hpp"
#include "prism/ibl/probe_passes.hpp"
#include "prism/image.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/math/view_camera.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/environment_to_cube.hpp"
#include "prism/passes/forward.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/passes/skybox.hpp"
#include "prism/passes/tonemap.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "view_settings.hpp"
#include "window_device.hpp"

struct FrameTarget {
  VkImage image = VK_NULL_HANDLE;  // the acquired swapchain image
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  VkExtent2D extent{0, 0};
};

class FrameRenderer {
 public:
  static prism::Result<std::unique_ptr<FrameRenderer>> create(prism::Context& context, const WindowDevice& device,
                                                              uint32_t cubeSize);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // The environment the global probe is baked from: an equirect image, rotated about +Y by
  // `rotationDegrees`; none: the built-in room captured at its centre. Re-bakes at the
  // next frame; the caller waits for the frames in flight first.
  prism::Status setEnvironment(std::optional<prism::ImageRgba32f> equirect, float rotationDegrees);
  bool hasImageEnvironment() const { return source_.has_value(); }
  uint32_t cubeSize() const { return cubeSize_; }
  bool bakes() const { return bake_; }  // the next frame re-bakes the global probe
  void setSkyboxSun(std::optional<prism::SunLight> sun) { sun_ = sun; }

  // Declares the frame; returns the swapchain image's version after "viewer.present",
  // which the UI pass and the screenshot copy continue from.
  prism::graph::Texture add(prism::graph::FrameGraph& graph, const prism::SceneView& scene,
                            const prism::passes::LocalProbes& local, const prism::math::ViewCamera& camera,
                            const glm::vec3& probe, const ViewSettings& settings, const FrameTarget& target);
  const prism::passes::ForwardPass& forward() const { return forward_; }

 private:
  FrameRenderer(const WindowDevice& device) : device_(&device) {}
  prism::passes::ProbeLighting globalProbe(prism::graph::FrameGraph& graph);
  prism::graph::Texture cross(prism::graph::FrameGraph& graph, prism::graph::Texture cube, uint32_t level) const;

  const WindowDevice* device_;
  prism::Context* context_ = nullptr;
  prism::ibl::ProbePasses probe_;
  prism::passes::CubemapCapture capture_;
  prism::passes::EnvironmentToCube toCube_;
  prism::passes::MipChain mips_;
  prism::passes::ForwardPass forward_;
  prism::passes::Skybox skybox_;
  prism::passes::TonemapPass tonemap_;
  std::optional<prism::scene::GpuScene> room_;   // what the default environment captures
  glm::vec3 roomProbe_{0.0f};                    // where it captures it
  std::optional<prism::ImageRgba32f> source_;    // the equirect as loaded
  std::optional<prism::graph::UploadedTexture> uploaded_;  // it rotated, on the device
  std::optional<prism::SunLight> sun_;
  prism::ibl::CubeStorage storage_;  // the global probe's: half, pre-exposed to fit the environment
  uint32_t cubeSize_ = 256;
  bool bake_ = true;
  MappedBuffer sh_;  // SH9 of the global probe (a buffer: persistent resources are textures)
};

// `equirect` turned about +Y by `degrees` (columns shifted, linear between texels).
prism::ImageRgba32f rotateEquirect(const prism::ImageRgba32f& equirect, float degrees);
