// A prefiltered probe as the passes that shade with it read it: what the IBL passes
// produce (ibl::ProbePasses) and the forward pass consumes, as frame graph handles.
#pragma once

#include <cstdint>

#include "prism/graph/resources.hpp"

namespace prism::passes {

enum class DiffuseSource : uint32_t { Sh9 = 0, IrradianceCube = 1 };

// Both diffuse sources must be given; the one ForwardSettings::diffuse names is used.
struct ProbeLighting {
  graph::Texture specular;    // RGBA32F cube, level m prefiltered for roughness m / (levels - 1)
  graph::Texture irradiance;  // RGBA32F cube: E(n)
  graph::Buffer sh;        // 9 vec4: SH9 radiance coefficients (math/sh9.hpp order), read as a uniform buffer
  graph::Texture brdfLut;  // RG16F split-sum (A, B)
};

}  // namespace prism::passes
