#version 460
// GGX-prefiltered radiance for a smooth level of the specular chain (split sum, N = V = R)
// as an adaptive quadrature over the tile tree (environment_tiles.glsl), exact where the
// lobe is sharp: no sampling, so no noise and no aliasing on small bright lights.
//
// Each work group (8 x 8 texels of one face, a cone of directions) first gathers the
// tiles it needs, together: from the roots down, a tile is opened into its children
// where its radius exceeds lobeOpening x its distance from the cone + peakOpening x
// roughness, so the lobe is nearly constant over every tile kept (Barnes-Hut), down to
// the texels under the lobe's peak. A kept tile is one light at its luminance-weighted
// mean direction; a texel is itself. Then every invocation sums the list: coherent work,
// no walk per invocation (on lavapipe 2.4x faster than one at the same settings).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "cube_map.glsl"
#include "environment_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0, std430) readonly buffer Tiles {
  vec4 tiles[];
};
layout(set = 0, binding = 1) uniform sampler2DArray tileTexels;  // the tree's mip of the environment
layout(set = 0, binding = 2) uniform writeonly image2DArray target;  // this level
#define RADIANCE_STORE_BINDING 3
#include "radiance_store.glsl"
layout(push_constant) uniform Push {
  float roughness;
  uint sourceSize;  // of the tree's mip
  uint levels;      // the roots' level
  float lobeOpening;
  float peakOpening;
} push;

const uint kInvocations = 64u;
const uint kFrontier = 2048u;  // tiles of one level to visit
const uint kKept = 512u;       // kept tiles and texels, summed (flushed) when this fills
const uint kSkipped = 0xffffffffu;

shared uint frontier[2][kFrontier];
shared uint frontierCount[2];
shared uint kept[kKept];
shared uint keptCount;

uint packTile(uint level, uint face, uint x, uint y) { return (level << 28) | (face << 24) | (y << 12) | x; }

// A light of the list: a texel, or a tile at its luminance-weighted mean direction.
struct Entry {
  vec3 direction;
  float solidAngle;
  vec3 power;  // sum L dOmega
};

// Entry `packed` of the list; level 0 is a texel of the tree's mip.
Entry loadEntry(uint packed) {
  const uint level = packed >> 28, face = (packed >> 24) & 15u;
  const uint y = (packed >> 12) & 4095u, x = packed & 4095u;
  if (level == 0u) {
    const vec3 d = cubeTexelDirection(face, uvec2(x, y), push.sourceSize);
    const float m = max(max(abs(d.x), abs(d.y)), abs(d.z));
    const float solidAngle = 4.0 / float(push.sourceSize * push.sourceSize) * m * m * m;
    const vec3 radiance = max(texelFetch(tileTexels, ivec3(x, y, face), 0).rgb, vec3(0.0));
    return Entry(d, solidAngle, radiance * solidAngle);
  }
  const uint grid = tileGrid(push.sourceSize, level);
  const uint light = tileLight(tileLevelStart(push.sourceSize, level) + (face * grid + y) * grid + x);
  const vec3 mean = tiles[light + 1u].xyz;
  return Entry(mean / max(length(mean), 1e-30), tiles[light].a, tiles[light].rgb);
}

// Sums the kept entries into (sum, weight) and empties the list. Called by the whole
// group. Each invocation of a subgroup loads one entry, and the subgroup sums them all
// through broadcasts: no shared memory, no barriers in the loop.
void flushKept(vec3 n, float k, inout vec3 sum, inout float weight) {
  const uint count = min(keptCount, kKept);
  for (uint base = 0u; base < count; base += gl_SubgroupSize) {
    const uint mine = base + gl_SubgroupInvocationID;
    const Entry e = mine < count ? loadEntry(kept[mine]) : Entry(vec3(0.0), 0.0, vec3(0.0));
    const uint here = min(gl_SubgroupSize, count - base);
    for (uint j = 0u; j < here; ++j) {
      const float nol = max(dot(n, subgroupBroadcast(e.direction, j)), 0.0);
      // D up to its constant factor (it cancels in sum / weight): (n.h)^2 = (1 + n.l) / 2.
      const float q = 1.0 + k * 0.5 * (1.0 + nol);
      const float w = nol / (q * q);
      sum += w * subgroupBroadcast(e.power, j);
      weight += w * subgroupBroadcast(e.solidAngle, j);
    }
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) keptCount = 0u;
  barrier();
}

void keep(uint packed) {
  const uint slot = atomicAdd(keptCount, 1u);
  if (slot < kKept) kept[slot] = packed;
}

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(target).x);
  const uint face = id.z;
  const vec3 n = cubeTexelDirection(face, min(id.xy, uvec2(size - 1u)), size);
  const float alpha = max(push.roughness * push.roughness, 1e-4);
  const float k = alpha * alpha - 1.0;

  // The group's cone: its square's centre and the chord to its farthest corner.
  const vec2 st0 = vec2(gl_WorkGroupID.xy * gl_WorkGroupSize.xy) / float(size);
  const vec2 st1 = min(vec2((gl_WorkGroupID.xy + 1u) * gl_WorkGroupSize.xy) / float(size), vec2(1.0));
  const vec3 centre = cubeDirection(face, 0.5 * (st0 + st1));
  float coneChord = 0.0;
  for (uint corner = 0u; corner < 4u; ++corner) {
    const vec2 st = vec2(corner == 1u || corner == 2u ? st1.x : st0.x, corner >= 2u ? st1.y : st0.y);
    coneChord = max(coneChord, length(cubeDirection(face, st) - centre));
  }
  const float peak = push.peakOpening * push.roughness;

  const uint rootGrid = tileGrid(push.sourceSize, push.levels);
  const uint roots = 6u * rootGrid * rootGrid;
  for (uint i = gl_LocalInvocationIndex; i < roots; i += kInvocations) {
    frontier[0][i] = packTile(push.levels, i / (rootGrid * rootGrid), i % rootGrid, (i / rootGrid) % rootGrid);
  }
  if (gl_LocalInvocationIndex == 0u) {
    frontierCount[0] = roots;
    keptCount = 0u;
  }
  barrier();

  vec3 sum = vec3(0.0);
  float weight = 0.0;
  const uint count = tileCount(push.sourceSize, push.levels);
  uint current = 0u;
  for (uint level = push.levels; level >= 1u; --level) {
    const uint next = current ^ 1u;
    const uint visiting = min(frontierCount[current], kFrontier);
    const uint grid = tileGrid(push.sourceSize, level);
    const uint start = tileLevelStart(push.sourceSize, level);
    barrier();
    if (gl_LocalInvocationIndex == 0u) frontierCount[next] = 0u;
    barrier();
    for (uint base = 0u; base < visiting; base += kInvocations) {
      const uint i = base + gl_LocalInvocationIndex;
      const uint packed = i < visiting ? frontier[current][i] : kSkipped;
      if (packed != kSkipped) {
        const uint tileFace = (packed >> 24) & 15u;
        const uint y = (packed >> 12) & 4095u, x = packed & 4095u;
        const uint tile = start + (tileFace * grid + y) * grid + x;
        const uint moments = tileMoments(count, tile);
        const vec3 geometric = vec3(tiles[moments].w, tiles[moments + 1u].w, tiles[moments + 2u].w);
        const vec3 direction = geometric / max(length(geometric), 1e-30);
        const float radius = tiles[tileLight(tile) + 1u].w;
        // Wholly behind every direction of the cone: no weight.
        const bool behind = dot(centre, direction) < -min(coneChord + radius, 1.0);
        const float distance = max(0.0, length(direction - centre) - coneChord);
        if (!behind && radius > push.lobeOpening * distance + peak) {
          if (level == 1u) {
            const uint texelSize = push.sourceSize;
            for (uint c = 0u; c < 4u; ++c) {
              const uint tx = 2u * x + (c & 1u), ty = 2u * y + (c >> 1u);
              if (tx < texelSize && ty < texelSize) keep(packTile(0u, tileFace, tx, ty));
            }
          } else {
            const uint childGrid = tileGrid(push.sourceSize, level - 1u);
            const uint slot = atomicAdd(frontierCount[next], 4u);
            for (uint c = 0u; c < 4u; ++c) {
              const uint cx = 2u * x + (c & 1u), cy = 2u * y + (c >> 1u);
              const bool inside = cx < childGrid && cy < childGrid;
              if (slot + 4u <= kFrontier) {
                frontier[next][slot + c] = inside ? packTile(level - 1u, tileFace, cx, cy) : kSkipped;
              } else if (slot + c < kFrontier) {
                frontier[next][slot + c] = kSkipped;  // no room: the tile is kept whole below
              }
            }
            if (slot + 4u > kFrontier) keep(packed);
          }
        } else if (!behind) {
          keep(packed);
        }
      }
      barrier();
      // Each round keeps at most 4 entries an invocation.
      if (keptCount + 4u * kInvocations > kKept) flushKept(n, k, sum, weight);
    }
    current = next;
  }
  flushKept(n, k, sum, weight);
  if (id.x < size && id.y < size) imageStore(target, ivec3(id), storedRadiance(sum / max(weight, 1e-30)));
}
