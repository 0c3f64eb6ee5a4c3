// The forward material pass (frame graph passes "forward.frame", "forward" and, for alpha
// BLEND, "forward.blended"): draws a SceneView from a camera into an RGBA32F radiance target
// with a D32 depth target, lit by a baked probe (the specular chain, SH9 or the irradiance
// cube, the BRDF LUT) and the scene's punctual lights. One pipeline per material variant
// (metal/rough, transmissive or classic shading; plain, vertex-displaced or tessellated
// geometry; normal detail or parallax mode; alpha mode; dispersion; 1 or 4 samples) and
// frame (local probes, punctual and disc lights, a debug view), made the first time a frame
// meets it and kept: steady-state frames create none. A draw's pipeline holds only the code
// its material and frame use (specialization constants), so a feature costs nothing where
// it is not used.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/math/view_camera.hpp"
#include "prism/passes/probe_lighting.hpp"
#include "prism/passes/scene_view.hpp"

namespace prism::passes {

struct DrawProbeList;  // the local probes a draw blends (src/passes/draw_probes.hpp)

// What the forward pass writes instead of shading, to look inside it (viewers, checks):
// values in [0, 1], meant for display without a tonemap curve.
enum class ForwardDebugView : uint32_t {
  None = 0,
  Normals = 1,       // the shading normal n (after normal, bump and parallax detail): n / 2 + 1/2
  Tangents = 2,      // the tangent frame's tangent: t / 2 + 1/2
  Uvs = 3,           // fract of the shading uv in red and green
  MipLevel = 4,      // the base colour texture's mip level read here, / 8 (a ramp: blue 0 .. red 8)
  DiffuseLight = 5,  // E(n) / pi from ForwardSettings::diffuse (SH9 or the irradiance cube), blended with local probes
};

struct ForwardSettings {
  math::ViewCamera camera;
  DiffuseSource diffuse = DiffuseSource::Sh9;
  bool multiScatter = true;  // compensate the energy single-scattering GGX loses at high roughness
  uint32_t samples = 1;      // 1, or kMsaaSamples: multisampled targets (Skybox or addBlended resolves them)
  // Box-projected (parallax-corrected) lookups for a probe captured at `probe` inside the
  // box [boxMin, boxMax] (a room, say).
  bool boxProjection = false;
  glm::vec3 boxMin{-1.0f}, boxMax{1.0f}, probe{0.0f};
  // The colour target starts as this; none when a skybox (or anything else) will cover
  // every pixel the scene leaves.
  std::optional<glm::vec4> clearColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  // The depth target starts cleared to 1 (far); false keeps it (a host's depth pre-pass).
  bool clearDepth = true;
  ForwardDebugView debugView = ForwardDebugView::None;
  // The colour target's format: of the target add(..., width, height) makes, and the one
  // prewarm makes pipelines for (set it to a given target's). R32G32B32A32_SFLOAT (Prism's
  // tools and files), R16G16B16A16_SFLOAT or B10G11R11_UFLOAT_PACK32 (a host's frame):
  // radiance past a format's largest finite value is written as that value, never Inf.
  VkFormat colorFormat = graph::kRadianceFormat;
  // Radiance is written x preExposure (the frame's exposure, so that a half target holds
  // bright scenes; the tonemap's exposure then applies what is left of it). The probe's
  // cubes are read at their own stored scales (ProbeLighting::scale, LocalProbes::scale).
  float preExposure = 1.0f;
};

class ForwardPass {
 public:
  static constexpr VkFormat kColorFormat = graph::kRadianceFormat;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
  static constexpr uint32_t kMsaaSamples = 4;

  static Result<ForwardPass> create(Context& context);
  // Makes, now, every pipeline a frame drawing `scene` with `settings` needs (its
  // materials' variants with what the frame adds: `localProbes` blended, the scene's
  // lights, settings.debugView and settings.samples), so no such frame creates one (a
  // first-use hitch otherwise). Call it again for each combination a level will use.
  Status prewarm(const SceneView& scene, const ForwardSettings& settings = {}, bool localProbes = false) const;
  // How many variant pipelines have been made so far (tests: a second frame makes none).
  size_t pipelineCount() const;

  struct Targets {
    graph::Texture color;  // linear radiance (multisampled with ForwardSettings::samples > 1)
    graph::Texture depth;  // 0 near .. 1 far, cleared to 1
    graph::Buffer frame;        // the frame constants, for addBlended
    graph::Buffer localProbes;  // the frame's local probe table, for addBlended
  };
  // Draws the scene's opaque and alpha-masked draws into `color` (ForwardSettings::colorFormat's formats) and
  // `depth` (kDepthFormat), of one size and settings.samples: a host's imported images or
  // an earlier pass's.
  Targets add(graph::FrameGraph& graph, const SceneView& scene, const ProbeLighting& lighting,
              const ForwardSettings& settings, graph::Texture color, graph::Texture depth) const;
  // The same into two new transient targets of width x height. The pass object and what
  // the scene view points at must outlive the graph's execution.
  Targets add(graph::FrameGraph& graph, const SceneView& scene, const ProbeLighting& lighting,
              const ForwardSettings& settings, uint32_t width, uint32_t height) const;
  // Pass "forward.blended": the alpha-BLEND draws over `targets` (after the sky, which
  // they do not occlude), back to front by their centres' distance from the eye, depth
  // tested but not written. With `resolve` multisampled colour is resolved: the returned
  // colour is then a new single-sampled texture. Without blended draws it adds no pass
  // (and resolves nothing).
  Targets addBlended(graph::FrameGraph& graph, const SceneView& scene, const ProbeLighting& lighting,
                     const ForwardSettings& settings, const Targets& targets, bool resolve) const;
  // The scene's blended draws, farthest from `eye` first.
  static std::vector<uint32_t> blendedBackToFront(const SceneView& scene, const glm::vec3& eye);

 private:
  enum Shading : uint32_t { kMetalRough = 0, kTransmissive = 1, kClassic = 2 };
  enum Alpha : uint32_t { kOpaque = 0, kMask = 1, kAlphaToCoverage = 2, kBlend = 3 };
  struct Bindings;  // what the draws read: frame constants, the probe, the scene's buffers
  Bindings readBindings(graph::Builder& b, graph::Buffer frame, graph::Buffer localProbes,
                        const ProbeLighting& lighting, const SceneView& scene) const;
  // What a frame adds to the variant of each of its draws.
  struct FrameVariant {
    bool multisampled = false;
    uint32_t features = 0;  // shaders/common/forward_shading.glsl's kFeatures bits of the frame
    ForwardDebugView debugView = ForwardDebugView::None;
    uint32_t colorTarget = 0;  // the colour target's format (passes/radiance_targets.hpp)
  };
  static FrameVariant frameVariant(const SceneView& scene, const ForwardSettings& settings, bool localProbes);
  // Checks the settings and makes the pipelines of `draws`, failing the pass on a problem.
  void prepare(graph::Builder& b, const SceneView& scene, const ForwardSettings& settings,
               const FrameVariant& frame, const std::vector<uint32_t>& draws,
               const std::vector<DrawProbeList>& probes) const;
  void record(graph::PassContext& pass, const Bindings& bindings, const SceneView& scene,
              const std::vector<uint32_t>& draws, const std::vector<DrawProbeList>& probes,
              const FrameVariant& frame, uint32_t width, uint32_t height) const;
  // shading | displacement << 2 | multisampled << 4 | normal detail << 5 | alpha mode << 8 |
  // surface textures << 10 (MaterialInfo::surfaceTextures, 5 bits) | debug view << 15 | the
  // draw's DrawProbeList::count << 18 | colour target << 21 | textures << 32 (MaterialInfo::textures, 12 bits) |
  // shaders/common/forward_shading.glsl's kFeatures << 44 (the frame's and the material's)
  static uint64_t variantOf(const MaterialInfo& material, const FrameVariant& frame, uint32_t drawProbes = 0);
  // The pipeline of `variant`, made now if this is its first use.
  Result<VkPipeline> pipeline(uint64_t variant) const;

  struct Impl;  // pipelines, layouts, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::passes
