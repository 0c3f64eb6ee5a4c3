#include "math/capture_camera.hpp"

namespace prism::math {

CubeFaceBasis cubeFaceBasis(CubeFace face) {
  // Read off directionFromCubeCoord: d = F + sc S + tc T on each face.
  switch (face) {
    case CubeFace::PositiveX:
      return {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}};
    case CubeFace::NegativeX:
      return {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    case CubeFace::PositiveY:
      return {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
    case CubeFace::NegativeY:
      return {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}};
    case CubeFace::PositiveZ:
      return {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}};
    case CubeFace::NegativeZ:
      return {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}};
  }
  return {};
}

glm::mat4 cubeFaceViewProjection(CubeFace face, const glm::vec3& probe, float near, float far) {
  const CubeFaceBasis basis = cubeFaceBasis(face);
  // Rows of the view rotation are S, T, F (glm is column-major: m[column][row]).
  glm::mat4 view(1.0f);
  for (int i = 0; i < 3; ++i) {
    view[i][0] = basis.right[i];
    view[i][1] = basis.down[i];
    view[i][2] = basis.forward[i];
  }
  view[3] = glm::vec4(-glm::vec3(view * glm::vec4(probe, 0.0f)), 1.0f);
  // 90 degrees: x/z and y/z are already clip x and y; depth maps [near, far] to [0, 1].
  glm::mat4 projection(0.0f);
  projection[0][0] = 1.0f;
  projection[1][1] = 1.0f;
  projection[2][2] = far / (far - near);
  projection[2][3] = 1.0f;
  projection[3][2] = -far * near / (far - near);
  return projection * view;
}

}  // namespace prism::math
