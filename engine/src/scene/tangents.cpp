#include "scene/tangents.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace prism::scene {
namespace {

// The angle at corner a of triangle (a, b, c); 0 for a degenerate corner.
float cornerAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const float lengths = glm::length(e1) * glm::length(e2);
  if (lengths <= 1e-20f) return 0.0f;
  return std::acos(std::clamp(glm::dot(e1, e2) / lengths, -1.0f, 1.0f));
}

glm::vec3 projectOnPlane(const glm::vec3& v, const glm::vec3& n) { return v - n * glm::dot(n, v); }

// Vertices split only by a UV seam (same position and normal, tangents agreeing in
// direction and handedness) share their sums, so a seam vertex sees the triangles on
// both sides as an inner vertex does: on a UV sphere, one-sided sums would lean half a
// segment towards their chords (3.75 degrees at 48 segments).
void weldSeams(std::span<const Vertex> vertices, const std::vector<bool>& used,
               std::vector<glm::vec3>& tangents, std::vector<glm::vec3>& bitangents) {
  std::vector<uint32_t> order;
  for (uint32_t i = 0; i < vertices.size(); ++i) {
    if (used[i]) order.push_back(i);
  }
  // Positions and normals compared on a grid (a seam's two ends are computed separately:
  // cos(2 pi) is not exactly cos(0) in floats): a millionth of the mesh's extent, 1e-4
  // for normals.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const uint32_t i : order) {
    lo = glm::min(lo, vertices[i].position);
    hi = glm::max(hi, vertices[i].position);
  }
  const float cell = std::max(1e-30f, 1e-6f * glm::length(hi - lo));
  std::vector<std::array<float, 6>> keys(vertices.size());
  for (const uint32_t i : order) {
    const Vertex& v = vertices[i];
    const glm::vec3 p = glm::round((v.position - lo) / cell), n = glm::round(glm::normalize(v.normal) * 1e4f);
    keys[i] = {p.x, p.y, p.z, n.x, n.y, n.z};
  }
  auto key = [&](uint32_t i) -> const std::array<float, 6>& { return keys[i]; };
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  const std::vector<glm::vec3> ownTangents = tangents, ownBitangents = bitangents;
  constexpr float kAgree = 0.866f;  // within 30 degrees
  for (size_t first = 0; first < order.size();) {
    size_t last = first + 1;
    while (last < order.size() && key(order[last]) == key(order[first])) ++last;
    for (size_t a = first; a < last; ++a) {
      for (size_t b = first; b < last; ++b) {
        const uint32_t i = order[a], j = order[b];
        if (i == j || glm::length(ownTangents[i]) == 0.0f || glm::length(ownTangents[j]) == 0.0f) continue;
        const bool sameDirection =
            glm::dot(glm::normalize(ownTangents[i]), glm::normalize(ownTangents[j])) > kAgree;
        const bool sameHandedness = glm::dot(ownBitangents[i], ownBitangents[j]) > 0.0f;
        if (sameDirection && sameHandedness) {
          tangents[i] += ownTangents[j];
          bitangents[i] += ownBitangents[j];
        }
      }
    }
    first = last;
  }
}

}  // namespace

void generateTangents(std::span<Vertex> vertices, std::span<const uint32_t> indices) {
  std::vector<glm::vec3> tangents(vertices.size(), glm::vec3(0.0f)),
      bitangents(vertices.size(), glm::vec3(0.0f));
  std::vector<bool> used(vertices.size(), false);
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t corner[3] = {indices[t], indices[t + 1], indices[t + 2]};
    const Vertex &v0 = vertices[corner[0]], &v1 = vertices[corner[1]], &v2 = vertices[corner[2]];
    const glm::vec3 e1 = v1.position - v0.position, e2 = v2.position - v0.position;
    const glm::vec2 d1 = v1.uv - v0.uv, d2 = v2.uv - v0.uv;
    const float area = d1.x * d2.y - d2.x * d1.y;  // signed, in uv space
    for (const uint32_t index : corner) used[index] = true;
    if (std::abs(area) < 1e-20f) continue;
    const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / area;
    const glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / area;
    for (int k = 0; k < 3; ++k) {
      const uint32_t here = corner[k];
      const float weight = cornerAngle(vertices[here].position, vertices[corner[(k + 1) % 3]].position,
                                       vertices[corner[(k + 2) % 3]].position);
      const glm::vec3 n = glm::normalize(vertices[here].normal);
      const glm::vec3 tangent = projectOnPlane(dPdu, n), bitangent = projectOnPlane(dPdv, n);
      const float tl = glm::length(tangent), bl = glm::length(bitangent);
      if (tl > 0.0f) tangents[here] += weight * tangent / tl;
      if (bl > 0.0f) bitangents[here] += weight * bitangent / bl;
    }
  }
  weldSeams(vertices, used, tangents, bitangents);
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (!used[i]) continue;
    const glm::vec3 n = glm::normalize(vertices[i].normal);
    glm::vec3 tangent = projectOnPlane(tangents[i], n);
    if (glm::length(tangent) < 1e-12f) {  // no uv area around it: any direction in the plane
      tangent = projectOnPlane(std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n);
    }
    tangent = glm::normalize(tangent);
    const float sign = glm::dot(glm::cross(n, tangent), bitangents[i]) < 0.0f ? -1.0f : 1.0f;
    vertices[i].tangent = glm::vec4(tangent, sign);
  }
}

}  // namespace prism::scene
