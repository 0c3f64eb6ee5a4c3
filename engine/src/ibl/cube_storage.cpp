#include "prism/ibl/cube_storage.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace prism::ibl {
namespace {

// Half's smallest normal value is 2^-14; a sky stored 16x above it keeps every bit of
// half's precision, below it the subnormals give them up.
constexpr double kLowestSky = 16.0 / 16384.0;

struct Radiance {
  double brightest = 0.0;  // of any channel, texel or irradiance
  double sky = 0.0;        // the median texel's brightest channel: the sky a sun is beside
};

Radiance measure(const ImageRgba32f& equirect) {
  double peak = 0.0, sums[3] = {0.0, 0.0, 0.0};
  std::vector<float> texels(size_t(equirect.width) * equirect.height);
  const double texelAngle = 2.0 * std::numbers::pi / equirect.width * std::numbers::pi / equirect.height;
  for (uint32_t y = 0; y < equirect.height; ++y) {
    const double solidAngle = texelAngle * std::sin(std::numbers::pi * (y + 0.5) / equirect.height);
    const float* row = equirect.pixels.data() + size_t(y) * equirect.width * 4;
    for (uint32_t x = 0; x < equirect.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double value = std::max(0.0f, row[4 * x + c]);
        peak = std::max(peak, value);
        sums[c] += value * solidAngle;
      }
      texels[size_t(y) * equirect.width + x] = std::max({row[4 * x], row[4 * x + 1], row[4 * x + 2], 0.0f});
    }
  }
  std::nth_element(texels.begin(), texels.begin() + texels.size() / 2, texels.end());
  const double power = std::max({sums[0], sums[1], sums[2]});
  // E(n) = sum L max(0, n.d) dOmega is at most pi x the peak and at most the whole sum.
  return {std::max(peak, std::min(std::numbers::pi * peak, power)),
          texels.empty() ? 0.0 : texels[texels.size() / 2]};
}

std::string formatted(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

float CubeStorage::largest() const { return format == VK_FORMAT_R16G16B16A16_SFLOAT ? kHalfMax : FLT_MAX; }

std::string CubeStorage::problem() const {
  if (format != VK_FORMAT_R16G16B16A16_SFLOAT && format != VK_FORMAT_R32G32B32A32_SFLOAT)
    return "a runtime cube is R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT";
  if (!(scale > 0.0f) || !std::isfinite(scale)) return "its scale (pre-exposure) must be finite and above 0";
  return {};
}

float brightestProbeValue(const ImageRgba32f& equirect) { return float(measure(equirect).brightest); }

Result<CubeStorage> fitCubeStorage(const ImageRgba32f& equirect, CubeStorage wanted,
                                   const std::string& source, Overrange overrange) {
  if (const std::string problem = wanted.problem(); !problem.empty()) return Error{source + ": " + problem};
  const Radiance radiance = measure(equirect);
  const double largest = wanted.largest();
  if (radiance.brightest * wanted.scale <= largest) return wanted;
  const double fits = largest / radiance.brightest;
  const std::string what = source + ": its probe reaches " + formatted(radiance.brightest) + ", " +
                           formatted(radiance.brightest * wanted.scale) + " at scale " +
                           formatted(wanted.scale) + ", past the cube format's largest value " +
                           formatted(largest);
  if (overrange == Overrange::Refuse || radiance.sky * fits < kLowestSky) {
    return Error{what +
                 ": take its sun out as a light (extractSun, prism-bake --extract-sun), store it at scale " +
                 formatted(fits) + " or less" +
                 (radiance.sky * fits < kLowestSky ? " (which drops its sky into half's subnormals)" : "") +
                 ", or store it as float32"};
  }
  wanted.scale = float(fits * (1.0 - 1e-6));  // rounded below, never past
  return wanted;
}

}  // namespace prism::ibl
