// Prism's one policy for hostile pixels in environment images (README, "Hostile pixels"):
// - negative radiance is clamped to 0 and counted (lossy-compressed HDRIs hold slightly
//   negative texels; left in, they darken whatever samples them);
// - NaN and infinity are an error naming the source, the count and the first position,
//   unless the caller asks for them to be replaced with 0 (counted).
// - radiance above kMaxRadiance is clamped to it and counted: a prefilter sums hundreds
//   of thousands of texels, and 3e38 overflowed the sums into black spheres;
// Alpha is not radiance and is left alone.
#pragma once

#include <cstddef>
#include <string>

#include "prism/image.hpp"

namespace prism {

enum class NonFinitePixels { Error, Zero };

// The largest radiance Prism integrates: 600x the sun's disc (about 1.6e9 nits), and far
// enough below float's 3.4e38 that no sum of a cube's texels overflows.
inline constexpr float kMaxRadiance = 1.0e12f;

struct PixelRepairs {
  size_t negative = 0;   // texels with a negative channel, now clamped to 0
  size_t nonFinite = 0;  // texels with a NaN or infinite channel, now 0 (NonFinitePixels::Zero)
  size_t tooBright = 0;  // texels with a channel above kMaxRadiance, now clamped to it
  // One line per kind repaired, naming `source` ("" when nothing was).
  std::string summary(const std::string& source) const;
};

// `source` names the image in the error (its file, or its file and face).
Result<PixelRepairs> applyRadiancePolicy(ImageRgba32f& image, const std::string& source,
                                         NonFinitePixels nonFinite = NonFinitePixels::Error);

// How many of `values` are NaN or infinite: writers refuse outputs that hold any.
size_t countNonFinite(const float* values, size_t count);

}  // namespace prism
