// Environment tiles (frame graph passes "<name>.tiles.<level>"): a quadtree of tiles over
// the texels of a cube's first mip no larger than kMaxLeafSize. A level-1 tile is 2x2
// texels, a level-k tile 2x2 tiles of level k - 1, up to the roots: the first level with
// at most 4x4 tiles a face. Each tile stores its power P = sum L dOmega, solid angle,
// luminance-weighted mean direction and angular radius (the tile as one light) and, per
// colour channel, its first moment M = sum L d dOmega, with the geometric moment
// G = sum d dOmega (shaders/environment_tiles.comp).
//
// Kernels over the sphere sum the tiles (shaders/common/environment_tiles_sum.glsl): a
// rough GGX level every tile of one level small against its lobe; the irradiance cosine
// the roots, exact above the horizon (n.M per channel), clipped across it, and opening
// bright tiles across it down to the texels. The cost follows the kernel's width instead
// of the source's resolution. One tree serves every pass that reads the same source.
#pragma once

#include <string>

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class EnvironmentTiles {
 public:
  static constexpr uint32_t kBranch = 2;         // a tile is kBranch x kBranch children
  static constexpr uint32_t kMaxLevels = 12;     // shaders/common/environment_tiles.glsl
  static constexpr uint32_t kMaxRootGrid = 4;    // roots per face side, at most
  static constexpr uint32_t kMaxLeafSize = 256;  // the leaves: texels of the first mip this small
  // Lights (P, solid angle), (luminance-weighted mean direction, radius) for every tile,
  // then moments (M_r, G.x), (M_g, G.y), (M_b, G.z) for every tile.
  static constexpr VkDeviceSize kTileBytes = 5 * 16;

  // The tree's shape for a `size` x `size` face.
  struct Tree {
    uint32_t mip = 0;                     // the source mip the leaves are texels of
    uint32_t size = 1;                    // its texels per face side
    uint32_t levels = 1;                  // tile levels; the roots are level `levels`
    uint32_t grid(uint32_t level) const;  // tiles per face side at `level` >= 1
    uint32_t tileCount() const;           // all levels
    // The coarsest level whose tiles' angular radius (at a face's centre) is at most
    // `radians`; level 1 when none is.
    uint32_t levelWithRadius(float radians) const;
  };
  static Tree tree(uint32_t sourceSize, uint32_t mipLevels);

  static Result<EnvironmentTiles> create(vk::ContextState& state);

  struct Tiles {
    graph::Buffer buffer;  // a new transient buffer, level 1 first
    Tree tree;
  };
  // Builds the tree of `source` (a cube; its mip chain is used when mip 0 is larger than
  // kMaxLeafSize).
  Tiles add(graph::FrameGraph& graph, graph::Texture source, const std::string& name) const;

 private:
  vk::ComputeProgram program_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
