// Reflection and refraction at a smooth interface, the CPU references of
// shaders/common/optics.glsl: the mirror direction, Snell's law, the exact dielectric
// Fresnel reflectance, and per-channel IORs for chromatic dispersion.
//
// Directions follow GLSL's reflect/refract: `incident` points towards the surface, the
// normal `n` is unit length and faces the side the light comes from (dot(incident, n) < 0).
#pragma once

#include <glm/vec3.hpp>

#include <optional>

namespace prism::math {

// Indices of refraction from the speed-of-light ratio c / v (DESIGN.md).
namespace ior {
inline constexpr float kAir = 1.0003f;
inline constexpr float kWater = 1.33f;
inline constexpr float kGlass = 1.5f;
inline constexpr float kSapphire = 1.77f;
inline constexpr float kDiamond = 2.42f;
}  // namespace ior

// R = I - 2 (N.I) N: for the view vector V = -I this is 2 (N.V) N - V.
glm::vec3 reflectDirection(const glm::vec3& incident, const glm::vec3& n);

// The transmitted direction for relative index eta = n1 / n2 (Snell: n1 sin(i) = n2 sin(t));
// nothing under total internal reflection.
std::optional<glm::vec3> refractDirection(const glm::vec3& incident, const glm::vec3& n, float eta);

// Unpolarized reflectance of a smooth dielectric interface, light arriving at cos(i) =
// `cosIncident` from the side of index n1, eta = n1 / n2; 1 under total internal reflection.
// At normal incidence it is ((n2 - n1) / (n2 + n1))^2.
float fresnelDielectric(float cosIncident, float eta);

// KHR_materials_dispersion: dispersion = 20 / Abbe number; with the index varying linearly
// between the Fraunhofer C (red) and F (blue) lines, n_F - n_C = (ior - 1) dispersion / 20.
// Returns (red, green, blue) = (ior - half, ior, ior + half) of that spread.
glm::vec3 dispersionIors(float ior, float dispersion);

}  // namespace prism::math
