// Runtime reflection probes: a set of local probes captured from the host's scene and
// re-captured while it runs, time-sliced under one GPU budget a frame (ProbeScheduler),
// and blended by the forward pass (passes::LocalProbes, math/probe_blend.hpp).
//
// Storage: one cube array per kind (ProbeSetDesc::storage: half by default, pre-exposed), two cubes per probe
// (its two versions): the specular chain (size x size, every level) and the irradiance (irradianceSize). Cube
// 2 probe + slot holds version `slot` of probe `probe`. A cycle writes the version that is not live; the
// forward pass reads the live one, named in the frame's own probe table, so no frame shades from a
// half-updated probe. Each probe also keeps its capture (a cube with its mip chain) between the frames of a
// cycle.
//
// A cycle's work items, one or more a frame as the budget allows: the six faces (each a
// capture of the scene state snapshotted at the cycle's first face: the draws and their
// transforms), the capture's mip chain with level 0, each prefiltered level (the runtime
// filter, runtimeSpecularFilter()), the irradiance. Every pass an item adds is named
// "<name>.<item>.p<probe>.<index>/<pass>", so measured() can feed the scheduler's cost
// model from GraphResources::passTimings().
//
// Needs the imageCubeArray device feature (DeviceRequirements::enableFeatures sets it).
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/ibl/cube_storage.hpp"
#include "prism/ibl/probe_scheduler.hpp"
#include "prism/image.hpp"
#include "prism/passes/probe_lighting.hpp"
#include "prism/passes/scene_view.hpp"
#include "prism/passes/specular_settings.hpp"

namespace prism::ibl {

// The runtime prefilter: filtered importance sampling at every level, 32 samples at level
// 1 doubling each level (no tile tree to rebuild per update). BENCHMARKS.md has its
// error per level beside the bake's defaults.
passes::SpecularSettings runtimeSpecularFilter();

struct ProbeSetDesc {
  std::string name = "probes";  // prefix of its persistent textures and pass names
  uint32_t capacity = 16;       // probes it can hold
  uint32_t size = 64;           // face size of each capture and specular chain (power of two, 4..512)
  // Irradiance is smooth, and its tile quadrature costs per texel (on lavapipe, a 64
  // capture: 23 ms at 16 a side, 9 at 8): 8 is the runtime default.
  uint32_t irradianceSize = 8;
  passes::SpecularSettings filter = runtimeSpecularFilter();
  // The capture's depth range and what it shows behind the scene.
  float near = 0.05f, far = 100.0f;
  glm::vec4 skyColor{0.0f, 0.0f, 0.0f, 1.0f};
  // The arrays' format and pre-exposure (the captures stay float32): what the set writes
  // past the format's range is clamped and counted (LocalProbes::clamped); a static probe
  // that does not fit is refused.
  CubeStorage storage;
};

struct ProbeDesc {
  glm::vec3 position{0.0f};        // where it captures
  math::ProbeInfluence influence;  // where it lights and how it blends
  bool boxProjection = false;      // parallax-corrected lookups against the projection box
  glm::vec3 projectionMin{-1.0f}, projectionMax{1.0f};
  ProbeSchedule schedule;
};

// A probe baked elsewhere: its specular chain (level 0 first) and irradiance cube.
struct BakedProbe {
  std::vector<CubeRgba32f> specular;
  CubeRgba32f irradiance;
};

// The probe of a prism-bake folder: specular.ktx2 and irradiance.ktx2 (float32, Vulkan's
// texels exactly; the folder's EXR cubes are resampled into OpenEXR's layout).
Result<BakedProbe> loadBakedProbe(const std::filesystem::path& folder);

class ProbeSet {
 public:
  static Result<ProbeSet> create(Context& context, const ProbeSetDesc& desc);

  // A probe, due at once (it needs a first version). An error past capacity or for a
  // box that is not a box.
  Result<uint32_t> addProbe(const ProbeDesc& probe);
  // A static probe: `baked` is uploaded by the next add() and never re-captured (its
  // schedule is not used). Its sizes must be the set's (size, the full chain of levels,
  // irradianceSize): another size is an error naming both (bake it at the set's size), as
  // is a value past the set's storage at its scale.
  Result<uint32_t> addStaticProbe(const ProbeDesc& probe, BakedProbe baked);
  uint32_t probeCount() const;
  const ProbeDesc& probe(uint32_t probe) const;
  const ProbeSetDesc& desc() const;

  // Host control: a probe's scene changed (a door opened), or update it whole in the
  // next frame (loading screens, teleports). generation() counts up the frame a new
  // version goes live.
  void markDirty(uint32_t probe);
  void updateNow(uint32_t probe);
  uint64_t generation(uint32_t probe) const;
  ProbeState state(uint32_t probe) const;
  ProbeScheduler& scheduler();
  const ProbeScheduler& scheduler() const;

  // Frame `frame` (one more each call): plans the work `budgetMs` allows, adds its passes
  // to `graph` (capturing `scene`, whose draws are snapshotted at each cycle's start),
  // and returns the probes the frame's forward pass reads (ProbeLighting::local). The
  // set and the scene's buffers must outlive the graph's execution.
  passes::LocalProbes add(graph::FrameGraph& graph, uint64_t frame, const SceneView& scene,
                          double budgetMs);
  // The work items the last add() planned, in recording order.
  const std::vector<ProbeWorkItem>& planned() const;

  // Feeds the scheduler's cost model with the GPU time of every work item in `timings`
  // (GraphResources::passTimings of a frame this set added work to).
  void measured(std::span<const graph::PassTiming> timings);

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::ibl
