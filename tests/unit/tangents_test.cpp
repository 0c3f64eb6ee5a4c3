// Tangent frames: generated tangents (MikkTSpace's definition) against the analytic
// dP/du of a UV sphere, the bitangent sign of mirrored UVs, glTF TANGENT read as given,
// and the CPU normal map from a height map.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

#include "image/normal_from_height.hpp"
#include "scene/mesh_builder.hpp"
#include "scene/tangents.hpp"

namespace prism::scene {
namespace {

constexpr float kDegrees = 3.14159265f / 180.0f;

TEST(Tangents, GeneratedMatchAnalyticOnAUvSphereAwayFromThePoles) {
  Scene scene;
  scene.materials.push_back({});
  MeshBuilder builder(scene);
  constexpr uint32_t kRings = 24, kSegments = 48;
  builder.sphere(glm::vec3(0.0f), 1.0f, kRings, kSegments, 0);
  builder.finish("sphere");
  float worst = 0.0f;
  uint32_t checked = 0;
  for (uint32_t ring = 0; ring <= kRings; ++ring) {
    const float theta = glm::pi<float>() * float(ring) / kRings;
    if (theta < 10.0f * kDegrees || theta > 170.0f * kDegrees) continue;
    for (uint32_t segment = 0; segment <= kSegments; ++segment) {
      const Vertex& v = scene.vertices[ring * (kSegments + 1) + segment];
      const float phi = glm::two_pi<float>() * float(segment) / kSegments;
      const glm::vec3 analytic(-std::sin(phi), 0.0f, std::cos(phi));  // dP/du: u grows with phi
      worst = std::max(worst, std::acos(std::clamp(glm::dot(glm::vec3(v.tangent), analytic), -1.0f, 1.0f)));
      EXPECT_EQ(v.tangent.w, 1.0f) << "N x T runs with dP/dv (v grows with theta)";
      EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
      ++checked;
    }
  }
  EXPECT_GT(checked, 900u);
  EXPECT_LT(worst / kDegrees, 1.0f) << "worst angle to the analytic tangent, degrees";
}

TEST(Tangents, MirroredUvsGiveANegativeBitangentSign) {
  std::vector<Vertex> vertices = {
      {{0, 0, 0}, {0, 0, 1}, {0, 0}}, {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}}};
  const std::vector<uint32_t> triangle = {0, 1, 2};
  generateTangents(vertices, triangle);
  EXPECT_EQ(vertices[0].tangent, glm::vec4(1, 0, 0, 1));
  for (Vertex& v : vertices) v.uv.y = -v.uv.y;  // v now grows towards -Y: mirrored
  generateTangents(vertices, triangle);
  EXPECT_EQ(vertices[0].tangent, glm::vec4(1, 0, 0, -1));
  for (Vertex& v : vertices) v.uv = {v.uv.y, v.uv.x};  // u along -Y, v along +X
  generateTangents(vertices, triangle);
  EXPECT_NEAR(vertices[1].tangent.y, -1.0f, 1e-6f);
}

TEST(Tangents, NormalMapFromHeightIsTheNegatedScaledGradient) {
  // h = x / width (a ramp in u, wrapping only at the edge): dh/du = 1 inside.
  ImageRgba32f height = ImageRgba32f::filled(8, 4, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 4; ++y) {
    for (uint32_t x = 0; x < 8; ++x) height.at(x, y)[0] = float(x) / 8.0f;
  }
  const ImageRgba32f normals = normalMapFromHeight(height, 0.5f);
  const glm::vec3 expected = glm::normalize(glm::vec3(-0.5f, 0.0f, 1.0f));
  const float* p = normals.at(3, 2);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], 0.5f * expected[c] + 0.5f, 1e-6f);
  EXPECT_NEAR(normals.at(0, 0)[0], 0.5f + 0.5f * glm::normalize(glm::vec3(1.5f, 0, 1)).x, 1e-5f)
      << "the wrap at the edge sees the ramp fall back";
}

}  // namespace
}  // namespace prism::scene
