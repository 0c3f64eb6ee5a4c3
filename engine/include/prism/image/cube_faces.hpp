// Six face images -> one cube, with sizes checked.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "prism/image.hpp"

namespace prism {

// Faces in layer order +X, -X, +Y, -Y, +Z, -Z, each already in Prism's orientation (s
// right, t down as the spec's table defines per face). All must be square and equal.
// `names` label the faces in errors (file paths, usually).
Result<CubeRgba32f> cubeFromFaces(std::array<ImageRgba32f, 6> faces, const std::array<std::string, 6>& names);

// Loads six files (any format loadImage reads) as a cube.
Result<CubeRgba32f> loadCubeFaces(const std::array<std::filesystem::path, 6>& paths);

// A horizontal cross of the faces for looking at (4 x 3 faces: +Y above, -X +Z +X -Z
// across, -Y below; seamless in Prism's orientation), Reinhard-tonemapped x / (1 + x).
ImageRgba32f cubeCrossPreview(const CubeRgba32f& cube);

// The +Z face of every level side by side, each scaled (nearest) to the first level's size,
// tonemapped like cubeCrossPreview.
ImageRgba32f levelStripPreview(const std::vector<CubeRgba32f>& levels);

}  // namespace prism
