// Relative luminance of linear Rec. 709 radiance: the photometric weights Prism ranks
// brightness by (the tile tree's luminance centroids, sun extraction, the photograph
// references of the tests).
#pragma once

#include <glm/vec3.hpp>

namespace prism::math {

inline double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
inline double luminance(const float* rgb) { return luminance(rgb[0], rgb[1], rgb[2]); }
inline double luminance(const glm::dvec3& rgb) { return luminance(rgb.r, rgb.g, rgb.b); }

}  // namespace prism::math
