#include "prism/image/radiance_policy.hpp"

#include <algorithm>
#include <cmath>

namespace prism {

std::string PixelRepairs::summary(const std::string& source) const {
  std::string lines;
  if (negative > 0)
    lines += source + ": " + std::to_string(negative) + " texels with negative radiance clamped to 0\n";
  if (nonFinite > 0) lines += source + ": " + std::to_string(nonFinite) + " NaN or infinite texels replaced with 0\n";
  if (tooBright > 0) {
    lines += source + ": " + std::to_string(tooBright) + " texels brighter than " +
             std::to_string(kMaxRadiance) + " clamped to it (the largest radiance Prism integrates)\n";
  }
  return lines;
}

Result<PixelRepairs> applyRadiancePolicy(ImageRgba32f& image, const std::string& source,
                                         NonFinitePixels nonFinite) {
  PixelRepairs repairs;
  size_t firstBad = SIZE_MAX;
  const size_t texels = image.pixels.size() / 4;
  for (size_t i = 0; i < texels; ++i) {
    float* p = &image.pixels[i * 4];
    bool finite = true, negative = false;
    for (int c = 0; c < 3; ++c) {
      finite = finite && std::isfinite(p[c]);
      negative = negative || p[c] < 0.0f;  // false for NaN
    }
    if (!finite) {
      if (firstBad == SIZE_MAX) firstBad = i;
      ++repairs.nonFinite;
      if (nonFinite == NonFinitePixels::Zero) p[0] = p[1] = p[2] = 0.0f;
      continue;
    }
    if (negative) {
      ++repairs.negative;
      for (int c = 0; c < 3; ++c) p[c] = std::max(p[c], 0.0f);
    }
    if (p[0] > kMaxRadiance || p[1] > kMaxRadiance || p[2] > kMaxRadiance) {
      ++repairs.tooBright;
      for (int c = 0; c < 3; ++c) p[c] = std::min(p[c], kMaxRadiance);
    }
  }
  if (repairs.nonFinite > 0 && nonFinite == NonFinitePixels::Error) {
    return Error{source + ": " + std::to_string(repairs.nonFinite) + " NaN or infinite texels, the first at x " +
                 std::to_string(firstBad % image.width) + ", y " + std::to_string(firstBad / image.width) +
                 " (they would spread into every output; replacing them with 0 is an option)"};
  }
  return repairs;
}

size_t countNonFinite(const float* values, size_t count) {
  size_t bad = 0;
  for (size_t i = 0; i < count; ++i) bad += std::isfinite(values[i]) ? 0 : 1;
  return bad;
}

}  // namespace prism
