// Tangent frames for tangent-space normal maps, generated the way MikkTSpace defines
// them (glTF's rule when a mesh has no TANGENT): per triangle, the directions in which
// u and v grow (dP/du, dP/dv); per vertex, their sum over its triangles weighted by the
// corner angle, with the tangent made orthogonal to the vertex normal and the sign w =
// sign((N x T) . dP/dv), so the shader's bitangent is w (N x T).
//
// Where this differs from MikkTSpace itself: vertices split only by a UV seam (same
// position and normal, tangents within 30 degrees and of one handedness) pool their sums,
// so seams get the tangent an unsplit vertex would; vertices are not split when the
// triangles around them disagree on the sign (glTF vertices are already split at UV
// seams); a vertex whose triangles have no usable UV area gets an arbitrary tangent
// perpendicular to its normal.
#pragma once

#include <span>

#include "prism/scene/scene.hpp"

namespace prism::scene {

// Fills vertices[i].tangent for every vertex the triangles in `indices` use.
void generateTangents(std::span<Vertex> vertices, std::span<const uint32_t> indices);

}  // namespace prism::scene
