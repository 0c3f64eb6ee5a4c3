#include "scene/mesh_builder.hpp"

#include "scene/tangents.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

namespace prism::scene {
namespace {

// A vertex whose light-map uv set is its uv (one unwrap for both).
Vertex vertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec2& uv) {
  Vertex v{position, normal, uv};
  v.uv1 = uv;
  return v;
}

}  // namespace

void MeshBuilder::triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t material) {
  for (auto& [owner, indices] : pending_) {
    if (owner == material) {
      indices.insert(indices.end(), {a, b, c});
      return;
    }
  }
  pending_.push_back({material, {a, b, c}});
}

void MeshBuilder::quad(const glm::vec3& corner, const glm::vec3& u, const glm::vec3& v, uint32_t material) {
  const glm::vec3 normal = glm::normalize(glm::cross(u, v));
  const auto base = uint32_t(scene_.vertices.size());
  scene_.vertices.push_back(vertex(corner, normal, {0, 0}));
  scene_.vertices.push_back(vertex(corner + u, normal, {1, 0}));
  scene_.vertices.push_back(vertex(corner + u + v, normal, {1, 1}));
  scene_.vertices.push_back(vertex(corner + v, normal, {0, 1}));
  triangle(base, base + 1, base + 2, material);
  triangle(base, base + 2, base + 3, material);
}

void MeshBuilder::box(const glm::vec3& c, const glm::vec3& h, uint32_t material) {
  const glm::vec3 x(2 * h.x, 0, 0), y(0, 2 * h.y, 0), z(0, 0, 2 * h.z);
  const glm::vec3 lo = c - h, hi = c + h;
  quad({hi.x, lo.y, hi.z}, -z, y, material);  // +X
  quad({lo.x, lo.y, lo.z}, z, y, material);   // -X
  quad({lo.x, hi.y, hi.z}, x, -z, material);  // +Y
  quad({lo.x, lo.y, lo.z}, x, z, material);   // -Y
  quad({lo.x, lo.y, hi.z}, x, y, material);   // +Z
  quad({hi.x, lo.y, lo.z}, -x, y, material);  // -Z
}

void MeshBuilder::sphere(const glm::vec3& centre, float radius, uint32_t rings, uint32_t segments,
                         uint32_t material) {
  const auto base = uint32_t(scene_.vertices.size());
  for (uint32_t ring = 0; ring <= rings; ++ring) {
    const float theta = glm::pi<float>() * float(ring) / float(rings);
    for (uint32_t segment = 0; segment <= segments; ++segment) {
      const float phi = glm::two_pi<float>() * float(segment) / float(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      scene_.vertices.push_back(
          vertex(centre + radius * n, n, {float(segment) / segments, float(ring) / rings}));
    }
  }
  for (uint32_t ring = 0; ring < rings; ++ring) {
    for (uint32_t segment = 0; segment < segments; ++segment) {
      const uint32_t a = base + ring * (segments + 1) + segment, b = a + segments + 1;
      triangle(a, a + 1, b, material);
      triangle(a + 1, b + 1, b, material);
    }
  }
}

uint32_t MeshBuilder::finish(const std::string& name, const glm::mat4& world) {
  Mesh mesh;
  mesh.name = name;
  for (auto& [material, indices] : pending_) {
    generateTangents(scene_.vertices, indices);
    mesh.primitives.push_back({uint32_t(scene_.indices.size()), uint32_t(indices.size()), material});
    scene_.indices.insert(scene_.indices.end(), indices.begin(), indices.end());
  }
  pending_.clear();
  scene_.meshes.push_back(std::move(mesh));
  scene_.instances.push_back({uint32_t(scene_.meshes.size() - 1), world});
  return uint32_t(scene_.meshes.size() - 1);
}

}  // namespace prism::scene
