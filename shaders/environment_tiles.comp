#version 460
// One level of the tile tree (environment_tiles.glsl): each invocation sums one tile
// from its 2x2 children, texels of the source mip for level 1, tiles of the level below
// otherwise.
// Per channel, P = sum L dOmega and M = sum L d dOmega; G = sum d dOmega; the solid
// angle; the luminance-weighted mean direction. The angular radius is the largest angle
// from G's direction to the corners.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "environment_tiles.glsl"
#include "sh9.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray source;  // the tree's mip, six layers
layout(set = 0, binding = 1, std430) buffer Tiles {
  vec4 tiles[];
};
layout(push_constant) uniform Push {
  uint size;   // texels per face side of the tree's mip
  uint level;  // the level this dispatch writes
  uint levels;
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint grid = tileGrid(push.size, push.level);
  const uint count = tileCount(push.size, push.levels);
  if (id.x >= grid || id.y >= grid) return;
  vec3 moment[3] = vec3[3](vec3(0.0), vec3(0.0), vec3(0.0));
  vec3 power = vec3(0.0);
  vec3 geometric = vec3(0.0);
  float solidAngle = 0.0;
  if (push.level == 1u) {
    for (uint y = id.y * kTileBranch; y < min(push.size, (id.y + 1u) * kTileBranch); ++y) {
      for (uint x = id.x * kTileBranch; x < min(push.size, (id.x + 1u) * kTileBranch); ++x) {
        const vec3 d = cubeTexelDirection(id.z, uvec2(x, y), push.size);
        const float omega = cubeTexelSolidAngle(uvec2(x, y), push.size);
        const vec3 radiance = max(texelFetch(source, ivec3(x, y, id.z), 0).rgb, vec3(0.0)) * omega;
        for (uint c = 0u; c < 3u; ++c) moment[c] += radiance[c] * d;
        power += radiance;
        geometric += omega * d;
        solidAngle += omega;
      }
    }
  } else {
    const uint childGrid = tileGrid(push.size, push.level - 1u);
    const uint childStart = tileLevelStart(push.size, push.level - 1u);
    for (uint y = id.y * kTileBranch; y < min(childGrid, (id.y + 1u) * kTileBranch); ++y) {
      for (uint x = id.x * kTileBranch; x < min(childGrid, (id.x + 1u) * kTileBranch); ++x) {
        const uint child = childStart + (id.z * childGrid + y) * childGrid + x;
        power += tiles[tileLight(child)].rgb;
        solidAngle += tiles[tileLight(child)].a;
        for (uint c = 0u; c < 3u; ++c) {
          moment[c] += tiles[tileMoments(count, child) + c].xyz;
          geometric[c] += tiles[tileMoments(count, child) + c].w;
        }
      }
    }
  }
  const vec3 centre = normalize(geometric);
  float nearest = 1.0;
  for (uint corner = 0u; corner < 4u; ++corner) {
    nearest = min(nearest, dot(centre, tileCorner(push.size, push.level, id.z, id.x, id.y, corner)));
  }
  const uint tile = tileLevelStart(push.size, push.level) + (id.z * grid + id.y) * grid + id.x;
  // The luminance-weighted mean direction (|m| < 1), where a lobe is taken for the whole
  // tile; the plain mean direction for a black tile.
  const vec3 luminance = 0.2126 * moment[0] + 0.7152 * moment[1] + 0.0722 * moment[2];
  const float luminancePower = dot(power, vec3(0.2126, 0.7152, 0.0722));
  tiles[tileLight(tile)] = vec4(power, solidAngle);
  tiles[tileLight(tile) + 1u] = vec4(luminancePower > 0.0 ? luminance / luminancePower : geometric / solidAngle,
                          acos(clamp(nearest, -1.0, 1.0)));
  for (uint c = 0u; c < 3u; ++c) tiles[tileMoments(count, tile) + c] = vec4(moment[c], geometric[c]);
}
