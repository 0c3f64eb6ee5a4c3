// A prefiltered probe as the passes that shade with it read it: what the IBL passes
// produce (ibl::ProbePasses) and the forward pass consumes, as frame graph handles.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

#include "prism/graph/resources.hpp"
#include "prism/math/probe_blend.hpp"

namespace prism::passes {

enum class DiffuseSource : uint32_t { Sh9 = 0, IrradianceCube = 1 };

// A local reflection probe as one frame reads it (ibl::ProbeSet fills these).
struct LocalProbe {
  math::ProbeInfluence influence;  // where it lights, and how it blends (math/probe_blend.hpp)
  glm::vec3 position{0.0f};        // where it was captured
  // Box-projected (parallax-corrected) lookups against this box, as ForwardSettings'.
  bool boxProjection = false;
  glm::vec3 projectionMin{-1.0f}, projectionMax{1.0f};
  uint32_t cube = 0;  // its live version: layers [6 cube, 6 cube + 6) of the arrays
};

// Local probes blended over the global probe: each shaded point takes up to
// math::kMaxBlendedProbes of them by math::blendProbes, the global probe the remainder.
// The table is this frame's own (the forward pass copies it into the frame's constants),
// so a later change to it never reaches a frame already recorded.
struct LocalProbes {
  static constexpr uint32_t kMaxProbes = 64;
  graph::Texture specular;         // cube array: cube i level m prefiltered for roughness m / (levels - 1)
  graph::Texture irradiance;       // cube array: E(n)
  float scale = 1.0f;              // the arrays hold radiance x scale (ibl/cube_storage.hpp)
  std::vector<LocalProbe> probes;  // none: the global probe alone
  graph::Buffer
      clamped;  // the frame's writes to the arrays: a uint32 at offset 0, the texels clamped (invalid: none)
};

// Both diffuse sources must be given; the one ForwardSettings::diffuse names is used.
struct ProbeLighting {
  graph::Texture specular;    // cube (RGBA16F or RGBA32F), level m prefiltered for roughness m / (levels - 1)
  graph::Texture irradiance;  // cube: E(n)
  float scale = 1.0f;         // both cubes hold radiance x scale (pre-exposure, ibl/cube_storage.hpp)
  graph::Buffer sh;        // 9 vec4: SH9 radiance coefficients (math/sh9.hpp order), read as a uniform buffer
  graph::Texture brdfLut;  // RG16F split-sum (A, B)
  LocalProbes local;       // optional
};

}  // namespace prism::passes
