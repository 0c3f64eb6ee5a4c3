// Brute-force references over every pixel of an equirect photograph (not of a cube made
// from it): what a bake of a photographed HDRI is judged against, in the tests and the
// specular bench. Errors are relative RMS of luminance over random texels.
#pragma once

#include <glm/vec3.hpp>

#include <utility>
#include <vector>

#include "prism/image.hpp"

namespace prism::test {

// One pixel of the photograph: its direction, exact solid angle and luminance.
struct PhotoPixel {
  glm::vec3 direction;
  double solidAngle, luminance;
};
std::vector<PhotoPixel> photoPixels(const ImageRgba32f& equirect);

// Irradiance at `probes` random texels against the cosine convolution of the pixels:
// (relative RMS, worst texel).
std::pair<double, double> photoIrradianceError(const CubeRgba32f& irradiance,
                                               const std::vector<PhotoPixel>& pixels, int probes = 384);

// Specular level `level` of `levels` at `probes` random texels against the GGX integral
// of the pixels (n = v = r, D times n.l, normalised by the weights' sum).
double photoSpecularError(const CubeRgba32f& cube, uint32_t level, uint32_t levels,
                          const std::vector<PhotoPixel>& pixels, int probes = 64);

}  // namespace prism::test
