// The specular chain studied against a brute-force CPU integral: the environments the
// tests and the benchmark use, a GPU run of the chain with per-level GPU times, and
// the per-level RMS relative error at random texels.
#pragma once

#include <glm/vec3.hpp>

#include <vector>

#include "passes/specular_prefilter.hpp"
#include "prism/context.hpp"
#include "prism/image.hpp"
#include "vk/resources.hpp"

namespace prism::test {

// A sky gradient with a bright sun: a disc 0.1 rad in radius at ~100x the sky, in a
// glow falling off as cos^64.
CubeRgba32f skyWithSun(uint32_t size);
// The stress case: a sun 0.05 rad in radius at ~2,000x the sky, no glow.
CubeRgba32f skyWithTinySun(uint32_t size);
// A checker of 0.1 and 4.0 cells about 15 degrees wide, in direction space.
CubeRgba32f highFrequencyChecker(uint32_t size);

// Brute force: the GGX-lobe-weighted mean of L(l) n.l over every source texel (N = V).
glm::dvec3 referencePrefilter(const CubeRgba32f& source, const glm::dvec3& n, float roughness);

struct SpecularRun {
  vk::Image chain;                 // RGBA16F cube, `levels` mips
  std::vector<double> levelGpuMs;  // per level, from timestamp queries
  double totalGpuMs = 0.0;         // all levels
};

// Prefilters `source` (mip chain built on the GPU) into `levels` levels.
Result<SpecularRun> runSpecularChain(Context& context, const CubeRgba32f& source, uint32_t levels,
                                     const passes::SpecularSettings& settings);

// Where levelErrors looks: anywhere, or only on the texels along the faces' edges (where
// a seam would show).
enum class Probes { Anywhere, FaceEdges };

// RMS relative error (over RGB) of levels 1.. of `chain` at `probes` random texels per
// level; entry 0 is unused.
Result<std::vector<double>> levelErrors(vk::ContextState& state, const CubeRgba32f& source,
                                        const vk::Image& chain, uint32_t levels, int probes = 200,
                                        Probes where = Probes::Anywhere);

}  // namespace prism::test
