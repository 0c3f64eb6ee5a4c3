// Everything a probe is prefiltered into, as one set of frame graph passes: from an
// environment cube (mip 0 written) to its mip chain, tile tree, GGX specular chain,
// irradiance cube, SH9 and the BRDF LUT. The bake tool reads the results back; the
// renderer hands them straight to the forward pass (passes::ProbeLighting).
#pragma once

#include "passes/brdf_lut.hpp"
#include "passes/environment_tiles.hpp"
#include "passes/irradiance_cube.hpp"
#include "passes/irradiance_sh.hpp"
#include "passes/mipgen.hpp"
#include "passes/probe_lighting.hpp"
#include "passes/specular_prefilter.hpp"

namespace prism::ibl {

struct ProbeSettings {
  passes::SpecularSettings specular;
  uint32_t irradianceSize = passes::IrradianceCube::kDefaultSize;
  uint32_t lutSize = passes::BrdfLut::kDefaultSize;
};

// Where the results go. Invalid handles become transient textures and buffers the graph
// creates (and may alias once read).
struct ProbeTargets {
  graph::Texture specular;       // RGBA16F cube, the environment's size, any mip count
  graph::Texture irradiance;     // RGBA16F cube
  graph::Buffer sh;              // at least IrradianceSh::kCoefficientBytes
  graph::Texture brdfLut;        // BrdfLut::kFormat
  graph::Texture averageAlbedo;  // BrdfLut::kAverageFormat, lutSize x 1
};

struct ProbeResults {
  graph::Texture environment;  // with its full mip chain
  passes::ProbeLighting lighting;
  graph::Texture averageAlbedo;
};

class ProbePasses {
 public:
  // Creates every pipeline, on two threads (a CPU device compiles each to machine code).
  static Result<ProbePasses> create(vk::ContextState& state);

  // `environment`: an RGBA16F cube with a full mip chain, mip 0 written. The pass objects
  // must outlive the graph's execution.
  ProbeResults add(graph::FrameGraph& graph, graph::Texture environment, const ProbeSettings& settings,
                   ProbeTargets targets = {}) const;

 private:
  passes::MipChain mips_;
  passes::EnvironmentTiles tiles_;
  passes::SpecularPrefilter specular_;
  passes::IrradianceCube irradiance_;
  passes::IrradianceSh sh_;
  passes::BrdfLut lut_;
};

}  // namespace prism::ibl
