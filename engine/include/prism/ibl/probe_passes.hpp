// Everything a probe is prefiltered into, as one set of frame graph passes: from an
// environment cube (mip 0 written) to its mip chain, tile tree, GGX specular chain,
// irradiance cube, SH9 and the BRDF LUT. A bake tool reads the results back; a renderer
// hands ProbeResults::lighting straight to the forward pass.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/ibl/cube_storage.hpp"
#include "prism/passes/probe_lighting.hpp"
#include "prism/passes/specular_settings.hpp"

namespace prism::ibl {

struct ProbeSettings {
  static constexpr uint32_t kDefaultIrradianceSize = 32;
  static constexpr uint32_t kDefaultLutSize = 128;
  passes::SpecularSettings specular;
  uint32_t irradianceSize = kDefaultIrradianceSize;  // per face
  uint32_t lutSize = kDefaultLutSize;
  // false: the environment's mip chain is built only if a probe pass reads it (FIS, or a
  // cube above EnvironmentTiles::kMaxLeafSize whose tile tree starts at a smaller mip);
  // a bake that keeps only mip 0 saves its memory. true: always (a skybox reads its LODs).
  bool environmentMips = true;
  // The specular chain's and irradiance cube's format and pre-exposure: half by default
  // (a host's runtime probe); CubeStorage::float32() for files. fitCubeStorage picks a
  // storage an environment fits.
  CubeStorage storage;

  // Prism's tools and files: float32 cubes at scale 1.
  static ProbeSettings offline() {
    ProbeSettings settings;
    settings.storage = CubeStorage::float32();
    return settings;
  }
};

// Where the results go. Invalid handles become transient textures and buffers the graph
// creates (and may alias once read).
struct ProbeTargets {
  static constexpr VkFormat kLutFormat = VK_FORMAT_R16G16_SFLOAT;         // (A, B)
  static constexpr VkFormat kAverageAlbedoFormat = VK_FORMAT_R32_SFLOAT;  // E_avg per LUT row
  static constexpr VkDeviceSize kShBytes = 9 * 4 * sizeof(float);         // 9 vec4
  graph::Texture specular;  // cube of ProbeSettings::storage's format, the environment's size, any mip count
  graph::Texture irradiance;     // cube of ProbeSettings::storage's format
  graph::Buffer sh;              // at least kShBytes
  graph::Texture brdfLut;        // kLutFormat
  graph::Texture averageAlbedo;  // kAverageAlbedoFormat, lutSize x 1
  graph::Buffer clamped;         // at least kClampedBytes
  static constexpr VkDeviceSize kClampedBytes = 16;
};

struct ProbeResults {
  graph::Texture environment;  // with its full mip chain (unless ProbeSettings::environmentMips said so)
  passes::ProbeLighting lighting;
  graph::Texture averageAlbedo;
  // A uint32 at offset 0: the texels of the two cubes clamped to the storage's largest
  // value (0 when the environment fit).
  graph::Buffer clamped;
};

class ProbePasses {
 public:
  // Creates every pipeline, on two threads (a CPU device compiles each to machine code).
  static Result<ProbePasses> create(Context& context);

  // `environment`: an RGBA32F cube with a full mip chain, mip 0 written. The pass objects
  // must outlive the graph's execution.
  ProbeResults add(graph::FrameGraph& graph, graph::Texture environment, const ProbeSettings& settings,
                   ProbeTargets targets = {}) const;

 private:
  struct Impl;  // the prefilter passes
  std::shared_ptr<const Impl> impl_;
};

}  // namespace prism::ibl
