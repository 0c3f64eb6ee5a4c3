// A tangent-space normal map from a height map: what bump mapping computes in the shader
// (passes/forward, shadingNormal), done once on the CPU. Central differences one texel
// apart, wrapping at the edges (a tiling texture): dh/du = (h[x+1] - h[x-1]) width / 2,
// and the tangent-space normal normalize(-s dh/du, -s dh/dv, 1), stored as 0.5 n + 0.5.
#pragma once

#include "prism/image.hpp"

namespace prism {

// `height`: the red channel; `bumpScale` s: height units per uv unit.
ImageRgba32f normalMapFromHeight(const ImageRgba32f& height, float bumpScale);

}  // namespace prism
