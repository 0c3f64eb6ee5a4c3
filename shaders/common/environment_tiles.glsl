// The tile tree's layout (engine/src/passes/environment_tiles.hpp): a quadtree over the
// texels of one source mip; level 1 first, each level face by face, row by row. Two
// arrays of vec4: first every tile as one light, (P, solid angle), (luminance-weighted
// mean direction m, angular radius); then every tile's moments, (M_r, G.x), (M_g, G.y),
// (M_b, G.z). (A sum over lights reads 32 contiguous bytes a tile.)
#ifndef PRISM_ENVIRONMENT_TILES_GLSL
#define PRISM_ENVIRONMENT_TILES_GLSL

const uint kTileMaxLevels = 12u;
const uint kTileBranch = 2u;  // children a side

// Corner `corner` (0..3, around the square) of tile (level, face, x, y) of a `size` face.
vec3 tileCorner(uint size, uint level, uint face, uint x, uint y, uint corner) {
  const uvec2 offset = uvec2(corner == 1u || corner == 2u ? 1u : 0u, corner >= 2u ? 1u : 0u);
  const vec2 st = min(vec2((uvec2(x, y) + offset) << level) / float(size), vec2(1.0));
  return cubeDirection(face, st);
}

// Tiles per face side at `level` >= 1 (a level-k tile spans 2^k texels a side).
uint tileGrid(uint size, uint level) { return (size + (1u << level) - 1u) >> level; }

// Index of the first tile of `level`.
uint tileLevelStart(uint size, uint level) {
  uint start = 0u;
  for (uint k = 1u; k < level; ++k) {
    const uint grid = tileGrid(size, k);
    start += 6u * grid * grid;
  }
  return start;
}

uint tileCount(uint size, uint levels) { return tileLevelStart(size, levels + 1u); }

// vec4 index of tile `tile`'s light, and of its moments in a tree of `count` tiles.
uint tileLight(uint tile) { return 2u * tile; }
uint tileMoments(uint count, uint tile) { return 2u * count + 3u * tile; }

#endif
