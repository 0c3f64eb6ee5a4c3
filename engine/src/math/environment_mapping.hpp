// The 2D environment layouts Prism converts to and from cubes. One function each way;
// shaders/common/environment_mapping.glsl is the same code for the GPU.
//
// World convention: right-handed, +Y up. Image coordinates (u, v) are in [0, 1], u to
// the right, v down the image.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace prism::math {

// Equirectangular (latitude-longitude): v = 0 is straight up (+Y), v = 1 straight down;
// the image centre (0.5, 0.5) looks along -Z, u = 0.75 along +X, u = 0 and 1 along +Z
// (the wrap seam). u = atan2(x, -z) / 2pi + 1/2, v = acos(y) / pi.
glm::vec2 equirectFromDirection(const glm::vec3& direction);
glm::vec3 directionFromEquirect(const glm::vec2& uv);

// Sphere map (mirror ball, Miller & Hoffman): an orthographic photo of a mirror ball
// taken from +Z looking along -Z. The ball's centre reflects +Z (back at the camera),
// its rim reflects -Z (straight behind the ball); up in the image is +Y. The unit
// disc x^2 + y^2 <= 1 with x = 2u - 1, y = 1 - 2v covers every direction.
glm::vec2 sphereMapFromDirection(const glm::vec3& direction);
glm::vec3 directionFromSphereMap(const glm::vec2& uv);  // outside the disc: clamped to the rim

}  // namespace prism::math
