// One frame rendered headless, start to finish in one frame graph: the environment
// (a CPU cube, an equirect or sphere-map image, or a capture of the scene), everything
// prefiltered from it (ibl::ProbePasses), the forward pass, the skybox and the tonemap,
// read back to the CPU. What prism-render and the forward-pass tests run.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "prism/graph/graph_resources.hpp"
#include "prism/ibl/probe_passes.hpp"
#include "prism/image.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/environment_to_cube.hpp"
#include "prism/passes/forward.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/passes/skybox.hpp"
#include "prism/passes/tonemap.hpp"
#include "prism/scene/gpu_scene.hpp"

namespace prism::render {

struct EnvironmentSource {
  enum class Kind { Cube, Image, Capture };
  Kind kind = Kind::Cube;
  const CubeRgba32f* cube = nullptr;    // Kind::Cube: faces in Prism's convention
  const ImageRgba32f* image = nullptr;  // Kind::Image
  passes::EnvironmentLayout layout = passes::EnvironmentLayout::Equirect;
  const scene::GpuScene* captureScene = nullptr;  // Kind::Capture: what the probe sees
  glm::vec3 probe{0.0f};
  uint32_t size = 256;  // the cube's size for Image and Capture

  // A capture of `scene` from `probe` into a `size` cube.
  static EnvironmentSource capture(const scene::GpuScene& scene, const glm::vec3& probe, uint32_t size) {
    EnvironmentSource source;
    source.kind = Kind::Capture;
    source.captureScene = &scene;
    source.probe = probe;
    source.size = size;
    return source;
  }
};

struct FrameSettings {
  uint32_t width = 1280, height = 720;
  passes::ForwardSettings forward;  // its camera is the frame's
  float skyboxLod = 0.0f;
  std::optional<SunLight> skyboxSun;  // a sun taken out of the environment, drawn back in the sky
  passes::TonemapSettings tonemap;
  bool linearOutput = false;  // RGBA32F radiance x exposure (use Tonemap::None) instead of 8-bit sRGB
  ibl::ProbeSettings probe = ibl::ProbeSettings::offline();
  // Local probes blended over the frame's probe (ProbeLighting::local), added to the
  // frame's graph while it is declared: a runtime probe set's add (ibl::ProbeSet), say.
  std::function<passes::LocalProbes(graph::FrameGraph&)> localProbes;
};

struct Frame {
  ImageRgba32f image;  // linear: display values after the tonemap, or radiance when linearOutput
  std::vector<graph::PassTiming> passTimes;
  VkDeviceSize peakTransientBytes = 0;       // with the graph's memory aliasing
  VkDeviceSize unaliasedTransientBytes = 0;  // what the same transients need without it
};

class OfflineRenderer {
 public:
  static Result<OfflineRenderer> create(Context& context);

  Result<Frame> render(Context& context, const scene::GpuScene& scene, const EnvironmentSource& environment,
                       const FrameSettings& settings) const;
  // The same frame on graph resources kept across frames (after the first frame of a
  // given shape, rebuilding it creates no Vulkan objects): turn timestamps on in them for
  // Frame::passTimes.
  Result<Frame> render(Context& context, graph::GraphResources& resources, const scene::GpuScene& scene,
                       const EnvironmentSource& environment, const FrameSettings& settings) const;
  const passes::ForwardPass& forwardPass() const { return forward_; }

 private:
  ibl::ProbePasses probe_;
  passes::CubemapCapture capture_;
  passes::EnvironmentToCube toCube_;
  passes::MipChain mips_;
  passes::ForwardPass forward_;
  passes::Skybox skybox_;
  passes::TonemapPass tonemap_;
};

}  // namespace prism::render
