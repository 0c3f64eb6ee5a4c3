#include "prism/image/sun_extraction.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "math/environment_mapping.hpp"
#include "math/luminance.hpp"

namespace prism {
namespace {

using math::luminance;

constexpr double kPi = 3.14159265358979323846;
constexpr int64_t kRingWidth = 2;  // texels around the region that are its surroundings

// An equirect texel's exact solid angle: a band of the sphere split into columns.
double rowSolidAngle(uint32_t y, uint32_t width, uint32_t height) {
  return 2.0 * kPi / width * (std::cos(kPi * y / height) - std::cos(kPi * (y + 1) / height));
}

glm::dvec3 texelDirection(uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
  return glm::dvec3(math::directionFromEquirect({(x + 0.5f) / width, (y + 0.5f) / height}));
}

// Calls visit(index) for every texel within `radius` texels of texel `at` (itself too),
// u wrapping around, v clamped at the poles.
template <typename Visit>
void forNeighbours(size_t at, int64_t radius, uint32_t width, uint32_t height, Visit visit) {
  const int64_t x0 = int64_t(at % width), y0 = int64_t(at / width);
  for (int64_t y = std::max<int64_t>(0, y0 - radius); y <= std::min<int64_t>(height - 1, y0 + radius); ++y) {
    for (int64_t dx = -radius; dx <= radius; ++dx) {
      visit(size_t(y) * width + size_t((x0 + dx + 2 * int64_t(width)) % width));
    }
  }
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}
std::string degrees(double radians) { return format("%.2f degrees", radians * 180.0 / kPi); }

}  // namespace

Result<SunLight> extractSun(ImageRgba32f& image, const std::string& name, const SunExtraction& options) {
  const uint32_t width = image.width, height = image.height;
  if (width == 0 || width != 2 * height)
    return Error{name + ": sun extraction needs an equirect image (2:1), got " + std::to_string(width) + "x" +
                 std::to_string(height)};
  if (!(options.threshold > 0.0f) || !(options.peakFraction >= 0.0f && options.peakFraction < 1.0f) ||
      !(options.maxRadius > 0.0f && options.maxRadius < 1.6f) ||
      !(options.minEnergyShare >= 0.0f && options.minEnergyShare < 1.0f))
    return Error{name + ": sun extraction settings out of range"};

  double total = 0.0, peak = -1.0;
  size_t brightest = 0;
  for (uint32_t y = 0; y < height; ++y) {
    const double omega = rowSolidAngle(y, width, height);
    for (uint32_t x = 0; x < width; ++x) {
      const double l = luminance(image.at(x, y));
      total += l * omega;
      if (l > peak) {
        peak = l;
        brightest = size_t(y) * width + x;
      }
    }
  }
  const double mean = total / (4.0 * kPi);
  const double cut = std::max(options.threshold * mean, options.peakFraction * peak);
  if (!(total > 0.0) || !(peak > cut))
    return Error{name + ": no sun: no texel is brighter than " + format("%g", options.threshold) +
                 "x the mean radiance"};

  // The region: texels above the cut connected to the brightest (8-neighbours, u wraps).
  enum : uint8_t { kOutside, kRegion, kRing };
  std::vector<uint8_t> mark(size_t(width) * height, kOutside);
  std::vector<size_t> region{brightest}, stack{brightest};
  mark[brightest] = kRegion;
  while (!stack.empty()) {
    const size_t at = stack.back();
    stack.pop_back();
    forNeighbours(at, 1, width, height, [&](size_t next) {
      if (mark[next] != kOutside || luminance(image.at(next % width, next / width)) <= cut) return;
      mark[next] = kRegion;
      region.push_back(next);
      stack.push_back(next);
    });
  }
  // Texels next to it hold the disc's edge below the cut: they are the sun's too.
  for (size_t i = 0, inner = region.size(); i < inner; ++i) {
    forNeighbours(region[i], 1, width, height, [&](size_t next) {
      if (mark[next] != kOutside) return;
      mark[next] = kRegion;
      region.push_back(next);
    });
  }
  // Its surroundings: a ring kRingWidth texels wide, their mean radiance per channel.
  glm::dvec3 ring(0.0);
  double ringOmega = 0.0;
  for (const size_t at : region) {
    forNeighbours(at, kRingWidth, width, height, [&](size_t next) {
      if (mark[next] != kOutside) return;
      mark[next] = kRing;
      const uint32_t x = uint32_t(next % width), y = uint32_t(next / width);
      const double omega = rowSolidAngle(y, width, height);
      const float* rgb = image.at(x, y);
      ring += omega * glm::dvec3(rgb[0], rgb[1], rgb[2]);
      ringOmega += omega;
    });
  }
  ring /= std::max(ringOmega, 1e-30);
  const double ringLuminance = luminance(ring);

  // The sun: what the region holds above its surroundings.
  glm::dvec3 power(0.0), moment(0.0);
  for (const size_t at : region) {
    const uint32_t x = uint32_t(at % width), y = uint32_t(at / width);
    const double omega = rowSolidAngle(y, width, height);
    const float* rgb = image.at(x, y);
    const glm::dvec3 excess = glm::dvec3(rgb[0], rgb[1], rgb[2]) - ring;
    power += omega * excess;
    moment += omega * (luminance(rgb) - ringLuminance) * texelDirection(x, y, width, height);
  }
  power = glm::max(power, glm::dvec3(0.0));
  const double powerLuminance = luminance(power);
  if (!(glm::length(moment) > 0.0)) return Error{name + ": no sun: the brightest region holds no energy"};
  const glm::dvec3 direction = glm::normalize(moment);
  double extent = 0.0;
  for (const size_t at : region) {
    const glm::dvec3 d = texelDirection(uint32_t(at % width), uint32_t(at / width), width, height);
    extent = std::max(extent, std::acos(std::clamp(glm::dot(d, direction), -1.0, 1.0)));
  }
  if (extent > options.maxRadius)
    return Error{name + ": no sun: the region brighter than " + format("%g", cut) + " reaches " +
                 degrees(extent) + " from its centre (a sun is within " + degrees(options.maxRadius) + ")"};
  const double share = powerLuminance / total;
  if (share < options.minEnergyShare)
    return Error{name + ": no sun: the brightest compact region holds " + std::to_string(100.0 * share) +
                 "% of the energy (a sun holds at least " + std::to_string(100.0 * options.minEnergyShare) +
                 "%)"};

  for (const size_t at : region) {
    float* rgb = image.at(uint32_t(at % width), uint32_t(at / width));
    rgb[0] = float(ring.r);
    rgb[1] = float(ring.g);
    rgb[2] = float(ring.b);
  }

  SunLight sun;
  sun.direction = glm::vec3(direction);
  // A disc of the peak's radiance holding the power: its solid angle, then its radius.
  const double solidAngle = std::min(powerLuminance / std::max(peak - ringLuminance, 1e-30), 2.0 * kPi);
  sun.angularRadius = float(std::acos(1.0 - solidAngle / (2.0 * kPi)));
  const double strongest = std::max({power.r, power.g, power.b});
  sun.color = glm::vec3(power / std::max(strongest, 1e-30));
  sun.intensity = float(strongest);
  sun.illuminance = float(powerLuminance);
  sun.energyShare = float(share);
  sun.texels = uint32_t(region.size());
  return sun;
}

glm::vec3 SunLight::discRadiance() const {
  const double solidAngle = 2.0 * kPi * (1.0 - std::cos(double(angularRadius)));
  return solidAngle > 0.0 ? color * float(intensity / solidAngle) : glm::vec3(0.0f);
}

std::string sunJson(const SunLight& sun) {
  std::ostringstream json;
  json.precision(9);
  const auto vec = [&](const glm::vec3& v) { json << "[" << v.x << ", " << v.y << ", " << v.z << "]"; };
  json << "{\n  \"direction\": ";
  vec(sun.direction);
  json << ",\n  \"angularRadius\": " << sun.angularRadius << ",\n  \"color\": ";
  vec(sun.color);
  json << ",\n  \"intensity\": " << sun.intensity << ",\n  \"illuminance\": " << sun.illuminance
       << ",\n  \"energyShare\": " << sun.energyShare << ",\n  \"texels\": " << sun.texels
       << ",\n  \"KHR_lights_punctual\": {\"lights\": [{\"name\": \"sun\", \"type\": \"directional\", "
          "\"color\": ";
  vec(sun.color);
  // A directional light shines along its node's -Z: a node rotated so -Z = -direction.
  json << ", \"intensity\": " << sun.intensity << ", \"extras\": {\"angularRadius\": " << sun.angularRadius
       << ", \"shinesAlong\": ";
  vec(-sun.direction);
  json << "}}]}\n}\n";
  return json.str();
}

}  // namespace prism
