// The sun of a photographed (or synthetic) equirect environment as a directional light,
// and the environment without it: a sun holds most of a daylight sky's energy in a few
// texels, which no prefilter samples well; lit analytically it is exact and sharp.
//
// Found as the connected region around the brightest texel whose luminance exceeds
// SunExtraction::threshold x the mean radiance (and a fraction of the peak); its light is
// what the region holds above its surroundings (the mean of a ring of texels around it),
// and the region is filled with that surrounding radiance.
#pragma once

#include <glm/vec3.hpp>

#include <string>

#include "prism/image.hpp"
#include "prism/result.hpp"

namespace prism {

struct SunExtraction {
  float threshold = 100.0f;      // texels brighter than this x the mean radiance may be the sun
  float peakFraction = 0.01f;    // ... and brighter than this x the brightest texel
  float maxRadius = 0.1f;        // radians: a brighter region wider than this is no sun
  float minEnergyShare = 0.05f;  // the least share of the environment's energy a sun holds
};

// A directional light of angular size (KHR_lights_punctual's directional light, plus
// its radius): the radiance it adds is illuminance / solid angle over a disc.
struct SunLight {
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // towards the sun (world, unit)
  float angularRadius = 0.0f;             // radians
  glm::vec3 color{1.0f};                  // linear, max component 1
  float intensity = 0.0f;                 // illuminance at normal incidence, per colour: color x intensity
  float illuminance = 0.0f;               // luminance of color x intensity (photometric weights)
  float energyShare = 0.0f;               // of the environment's total (sum L dOmega, luminance)
  uint32_t texels = 0;                    // the region's size

  // The radiance the sun adds in the directions of its disc: color x intensity over the
  // disc's solid angle (0 for a sun of no size).
  glm::vec3 discRadiance() const;
};

// Finds the sun of `equirect` (2:1, linear radiance), removes it (the region filled with
// its surroundings) and returns it; an error naming `name` and why when none is found
// (no region bright and compact enough, or holding too little of the energy).
Result<SunLight> extractSun(ImageRgba32f& equirect, const std::string& name,
                            const SunExtraction& options = {});

// sun.json: the light's fields plus a KHR_lights_punctual "lights" entry for glTF.
std::string sunJson(const SunLight& sun);

}  // namespace prism
