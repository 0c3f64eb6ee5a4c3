// Environment tiles (frame graph pass "<name>.tiles"): cuts the first mip of a cube no
// larger than kMaxSourceSize (the cube needs its mip chain) into at most grid x grid
// tiles per face, each summed into one light with its exact power, solid angle and
// luminance-weighted mean direction (shaders/environment_tiles.comp). Wide kernels
// (the irradiance cosine, rough GGX lobes) then sum 6 grid^2 lights instead of every
// texel, a cost that no longer grows with the source's resolution.
#pragma once

#include <string>

#include "prism/graph/frame_graph.hpp"
#include "vk/compute_program.hpp"

namespace prism::passes {

class EnvironmentTiles {
 public:
  static constexpr uint32_t kMaxSourceSize = 128;
  static constexpr uint32_t kDefaultGrid = 32;
  static constexpr VkDeviceSize kTileBytes = 2 * 16;  // (m, spread), (P, solid angle)

  // Which source mip is read and how it is cut into tiles.
  struct Tiling {
    uint32_t mip = 0;
    uint32_t tileTexels = 1;  // per tile side
    uint32_t grid = 1;        // tiles per face side
    uint32_t tileCount() const { return 6 * grid * grid; }
  };
  static Tiling tiling(uint32_t sourceSize, uint32_t mipLevels, uint32_t maxGrid = kDefaultGrid);

  static Result<EnvironmentTiles> create(Context::State& state);

  struct Tiles {
    graph::Buffer buffer;  // a new transient buffer of `count` tiles
    uint32_t count = 0;
  };
  Tiles add(graph::FrameGraph& graph, graph::Texture source, const std::string& name,
                    uint32_t maxGrid = kDefaultGrid) const;

 private:
  vk::ComputeProgram program_;
  vk::Sampler sampler_;
};

}  // namespace prism::passes
