#include "photo_reference.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "math/cube_map.hpp"
#include "math/environment_mapping.hpp"
#include "math/ggx.hpp"
#include "math/luminance.hpp"

namespace prism::test {
namespace {

using math::luminance;

struct Probe {
  uint32_t face, x, y;
};

std::vector<Probe> randomProbes(uint32_t size, int count, uint32_t seed) {
  std::mt19937 random(seed);
  std::vector<Probe> probes(count);
  for (Probe& p : probes) p = {uint32_t(random() % 6), uint32_t(random() % size), uint32_t(random() % size)};
  return probes;
}

// The relative error at each probe, the brute force split over the cores.
template <typename Reference>
std::vector<double> relativeErrors(const CubeRgba32f& cube, const std::vector<Probe>& probes,
                                   Reference reference) {
  std::vector<double> errors(probes.size());
  const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers; ++w) {
    threads.emplace_back([&, w] {
      for (size_t i = w; i < probes.size(); i += workers) {
        const Probe& p = probes[i];
        const glm::vec3 n = math::cubeTexelDirection(math::CubeFace(p.face), p.x, p.y, cube.size);
        const double expected = reference(n);
        errors[i] = (luminance(cube.faces[p.face].at(p.x, p.y)) - expected) / expected;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  return errors;
}

double rms(const std::vector<double>& errors) {
  double sum = 0.0;
  for (const double e : errors) sum += e * e;
  return std::sqrt(sum / double(errors.size()));
}

}  // namespace

std::vector<PhotoPixel> photoPixels(const ImageRgba32f& image) {
  std::vector<PhotoPixel> pixels;
  pixels.reserve(size_t(image.width) * image.height);
  for (uint32_t y = 0; y < image.height; ++y) {
    const double omega = 2.0 * M_PI / image.width *
                         (std::cos(M_PI * y / image.height) - std::cos(M_PI * (y + 1) / image.height));
    for (uint32_t x = 0; x < image.width; ++x) {
      const glm::vec3 d = math::directionFromEquirect({(x + 0.5f) / image.width, (y + 0.5f) / image.height});
      pixels.push_back({d, omega, luminance(image.at(x, y))});
    }
  }
  return pixels;
}

std::pair<double, double> photoIrradianceError(const CubeRgba32f& irradiance,
                                               const std::vector<PhotoPixel>& pixels, int probes) {
  const std::vector<double> errors =
      relativeErrors(irradiance, randomProbes(irradiance.size, probes, 17), [&](const glm::vec3& n) {
        double sum = 0.0;
        for (const PhotoPixel& p : pixels)
          sum += p.luminance * p.solidAngle * std::max(0.0f, glm::dot(n, p.direction));
        return sum;
      });
  double worst = 0.0;
  for (const double e : errors) worst = std::max(worst, std::abs(e));
  return {rms(errors), worst};
}

double photoSpecularError(const CubeRgba32f& cube, uint32_t level, uint32_t levels,
                          const std::vector<PhotoPixel>& pixels, int probes) {
  const float roughness = math::roughnessForMip(level, levels);
  const float alpha = std::max(roughness * roughness, 1e-4f);
  return rms(relativeErrors(cube, randomProbes(cube.size, probes, 23 + level), [&](const glm::vec3& n) {
    double sum = 0.0, weights = 0.0;
    for (const PhotoPixel& p : pixels) {
      const float nol = glm::dot(n, p.direction);
      if (nol <= 0.0f) continue;
      const double w =
          math::ggxDistribution(glm::dot(n, glm::normalize(n + p.direction)), alpha) * nol * p.solidAngle;
      sum += w * p.luminance;
      weights += w;
    }
    return sum / weights;
  }));
}

}  // namespace prism::test
