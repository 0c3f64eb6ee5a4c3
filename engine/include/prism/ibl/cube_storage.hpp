// How a runtime cube stores radiance: the global probe's specular chain and irradiance
// cube (ProbeSettings::storage) and a ProbeSet's arrays (ProbeSetDesc::storage).
//
// Half precision is the runtime default (half the memory and bandwidth of float32), with
// pre-exposure as Frostbite and Filament do it: a cube stores radiance x `scale` (the
// frame's exposure when it was written, or a scale that makes it fit), the scale travels
// with it (ProbeLighting::scale, LocalProbes::scale), and every reader divides by it. A
// half cube holds nothing above 65,504: Prism's writes clamp there and count what they
// clamped (never Inf), and fitCubeStorage applies the rule for an environment before it is
// stored: take the sun out (extractSun), lower the scale, or refuse by name.
// Prism's tools and files stay float32 at scale 1 (CubeStorage::float32()).
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "prism/image.hpp"
#include "prism/result.hpp"

namespace prism::ibl {

struct CubeStorage {
  static constexpr float kHalfMax = 65504.0f;
  VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;  // or VK_FORMAT_R32G32B32A32_SFLOAT
  float scale = 1.0f;                               // what is stored is radiance x scale

  static CubeStorage float32() { return {VK_FORMAT_R32G32B32A32_SFLOAT, 1.0f}; }
  // The format's largest finite value: what a write past it is clamped to.
  float largest() const;
  // Why this storage cannot be used; empty when it can.
  std::string problem() const;
};

// What fitCubeStorage does with an environment too bright for the storage asked for.
enum class Overrange {
  Refuse,   // an error naming the source, its brightest radiance and the choices
  Rescale,  // a lower scale that fits (refused still where the median texel, the sky, would fall
            // below half's normal range)
};

// The brightest value a probe made from `equirect` holds: its brightest texel, or its
// irradiance (at most the smaller of pi x that and the whole sphere's sum of L dOmega).
float brightestProbeValue(const ImageRgba32f& equirect);

// The 65,504 rule: `wanted` when `equirect` x wanted.scale fits its format; otherwise, by
// `overrange`, an error naming `source` or `wanted` with the largest scale that fits.
Result<CubeStorage> fitCubeStorage(const ImageRgba32f& equirect, CubeStorage wanted,
                                   const std::string& source, Overrange overrange = Overrange::Refuse);

}  // namespace prism::ibl
