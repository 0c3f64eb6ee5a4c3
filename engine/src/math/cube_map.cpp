#include "math/cube_map.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace prism::math {

CubeCoord cubeCoordFromDirection(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  CubeFace face = CubeFace::PositiveX;
  float sc = 0.0f, tc = 0.0f, ma = 1.0f;
  // The spec's table: major axis, then (sc, tc) per face.
  if (a.x >= a.y && a.x >= a.z) {
    ma = a.x;
    face = d.x >= 0 ? CubeFace::PositiveX : CubeFace::NegativeX;
    sc = d.x >= 0 ? -d.z : d.z;
    tc = -d.y;
  } else if (a.y >= a.z) {
    ma = a.y;
    face = d.y >= 0 ? CubeFace::PositiveY : CubeFace::NegativeY;
    sc = d.x;
    tc = d.y >= 0 ? d.z : -d.z;
  } else {
    ma = a.z;
    face = d.z >= 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ;
    sc = d.z >= 0 ? d.x : -d.x;
    tc = -d.y;
  }
  return {face, 0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f)};
}

glm::vec3 directionFromCubeCoord(const CubeCoord& coord) {
  const float sc = 2.0f * coord.s - 1.0f;
  const float tc = 2.0f * coord.t - 1.0f;
  glm::vec3 d(0.0f);
  switch (coord.face) {
    case CubeFace::PositiveX:
      d = {1.0f, -tc, -sc};
      break;
    case CubeFace::NegativeX:
      d = {-1.0f, -tc, sc};
      break;
    case CubeFace::PositiveY:
      d = {sc, 1.0f, tc};
      break;
    case CubeFace::NegativeY:
      d = {sc, -1.0f, -tc};
      break;
    case CubeFace::PositiveZ:
      d = {sc, -tc, 1.0f};
      break;
    case CubeFace::NegativeZ:
      d = {-sc, -tc, -1.0f};
      break;
  }
  return glm::normalize(d);
}

glm::vec3 cubeTexelDirection(CubeFace face, uint32_t x, uint32_t y, uint32_t size) {
  return directionFromCubeCoord({face, (float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size)});
}

namespace {
// Solid angle of the face region from (0, 0) to (x, y), in [-1, 1] face coordinates
// at unit distance: the integral of 1 / (1 + u^2 + v^2)^(3/2).
double cornerArea(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }
}  // namespace

double cubeTexelSolidAngle(uint32_t x, uint32_t y, uint32_t size) {
  const double step = 2.0 / size;
  const double x0 = -1.0 + x * step, x1 = x0 + step;
  const double y0 = -1.0 + y * step, y1 = y0 + step;
  return cornerArea(x0, y0) - cornerArea(x0, y1) - cornerArea(x1, y0) + cornerArea(x1, y1);
}

}  // namespace prism::math
