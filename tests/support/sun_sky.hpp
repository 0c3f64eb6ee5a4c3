// A synthetic daylight sky with a known sun, as an equirect: a smooth gradient plus a
// disc of uniform radiance, each texel's share of the disc supersampled, so the sun's
// direction, radius and illuminance are known exactly.
#pragma once

#include <glm/vec3.hpp>

#include "prism/image.hpp"

namespace prism::test {

struct DiscSun {
  glm::vec3 direction;        // unit, towards the sun
  float angularRadius;        // radians
  glm::vec3 radiance;         // above the sky, inside the disc
  float illuminance() const;  // luminance of radiance x the disc's solid angle
};

// The tests' sun: 1.5 degrees in radius, ~2,000x the sky, high in the +Z half of the sky
// (behind the showcase camera, lighting the spheres' fronts).
DiscSun daylightSun();

// The sky alone at `direction`: brighter and bluer towards the zenith, dim ground.
glm::vec3 smoothSky(const glm::vec3& direction);

// `width` x width / 2: smoothSky, plus `sun` unless `withSun` is false.
ImageRgba32f sunSky(uint32_t width, const DiscSun& sun, bool withSun = true);

}  // namespace prism::test
