// The CPU reference for solid glass spheres: what a view ray meeting a sphere sees, with
// every interface's Fresnel term and the light that reflects inside and leaves later.
// Each chord of a sphere meets the surface at the same angle, so the k-th exit (after k
// internal reflections) carries (1 - R)^2 R^k of the light, in a closed-form direction.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

#include "math/optics.hpp"

namespace prism::test {

struct SolidGlass {
  float ior = 1.5f;
  float dispersion = 0.0f;     // KHR_materials_dispersion
  glm::vec3 sigma{0.0f};       // absorption per unit length
  int internalReflections = 64;  // summed; R^64 is far below any test's tolerance
};

// `environment(direction)` -> radiance. `ray` meets the sphere at `hit` from outside.
template <typename Environment>
glm::vec3 solidSphereRadiance(const glm::vec3& hit, const glm::vec3& ray, const glm::vec3& centre, float radius,
                              const SolidGlass& glass, Environment environment) {
  const glm::vec3 n = glm::normalize(hit - centre);
  const float fresnel = math::fresnelDielectric(glm::dot(n, -ray), 1.0f / glass.ior);
  const glm::vec3 iors = math::dispersionIors(glass.ior, glass.dispersion);
  glm::vec3 through(0.0f);
  for (int c = 0; c < 3; ++c) {
    glm::vec3 direction = *math::refractDirection(ray, n, 1.0f / iors[c]);
    const float cosInside = glm::dot(direction, -n);
    const float chord = 2.0f * radius * cosInside;
    const float reflectance = math::fresnelDielectric(cosInside, iors[c]);
    glm::vec3 point = hit;
    float carried = 1.0f - reflectance;
    for (int k = 0; k <= glass.internalReflections; ++k) {
      point += direction * chord;
      carried *= std::exp(-glass.sigma[c] * chord);
      const glm::vec3 exitNormal = glm::normalize(point - centre);
      through[c] += carried * environment(*math::refractDirection(direction, -exitNormal, iors[c]))[c];
      direction = math::reflectDirection(direction, exitNormal);
      carried *= reflectance;
    }
  }
  return fresnel * environment(math::reflectDirection(ray, n)) + (1.0f - fresnel) * through;
}

}  // namespace prism::test
