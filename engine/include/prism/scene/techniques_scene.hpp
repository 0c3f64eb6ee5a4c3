// "Texture techniques": one panel per surface-detail and texture-mapping technique on a
// 5 x 4 grid, in reading order (techniquePanels()), lit by a low key light and whatever
// probe it is given. Each panel is its own mesh instance centred on its cell, so object
// space (procedural and volume textures) is the panel's own.
#pragma once

#include <string>
#include <vector>

#include "prism/image.hpp"
#include "prism/scene/scene.hpp"

namespace prism::scene {

struct TechniquePanel {
  std::string name;  // e.g. "parallax_occlusion_shadowed"
  uint32_t column, row;
};

inline constexpr uint32_t kTechniqueColumns = 5, kTechniqueRows = 4;

const std::vector<TechniquePanel>& techniquePanels();

// The grid, with a camera named "techniques" that frames it exactly: cell (c, r) is the
// image's rectangle [c, c + 1) x [r, r + 1) in units of width / 5 and height / 4 (render
// at a 5:4 aspect).
Scene techniquesScene();

// Raised square tiles with soft bevels, `cellsU` x `cellsV` over the texture (a tiling
// height map in the red channel).
ImageRgba32f raisedTiles(uint32_t size, uint32_t cellsU, uint32_t cellsV);

}  // namespace prism::scene
