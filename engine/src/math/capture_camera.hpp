// The six 90-degree cameras of a cube capture. Face f's camera looks along the face's
// axis F; clip x runs along S and clip y along T, the directions in which the spec's
// s and t grow on that face. So the pixel at (s, t) of the rendered face image shows
// the scene in direction F + (2s-1) S + (2t-1) T: exactly what texture(samplerCube, d)
// reads there. Depth is Vulkan's [0, 1], 1 at `far`.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/cube_map.hpp"

namespace prism::math {

struct CubeFaceBasis {
  glm::vec3 forward;  // F: the face's axis
  glm::vec3 right;    // S: where s grows (clip +x)
  glm::vec3 down;     // T: where t grows (clip +y, down the image in Vulkan)
};

CubeFaceBasis cubeFaceBasis(CubeFace face);

// World -> clip for face `face` of a probe at `probe`.
glm::mat4 cubeFaceViewProjection(CubeFace face, const glm::vec3& probe, float near, float far);

}  // namespace prism::math
