// Sums a kernel k(n, l) max(0, n.l) over the environment from the tile tree
// (environment_tiles.glsl). The including shader declares its work group size (64
// invocations at most), `tiles` (readonly vec4 buffer) and `tileTexels`
// (sampler2DArray: the tree's source mip, six layers) first.
//
// A tile wholly above the horizon is one light: the cosine is exact per channel (n.M)
// and a GGX lobe is taken at the tile's luminance centroid. A tile across the horizon is
// clipped to it (exact for a tile of one radiance; where the light sits inside comes
// from M). sumTileLevel sums every tile of one level; sumTileTree starts from the roots
// and opens tiles across the horizon that are larger than `horizonRadius` or brighter
// than kTileBright times the mean radiance (a sun), down to the texels, which are
// summed exactly as the brute-force reference does.
//
// No transcendentals: CPU devices evaluate those lane by lane.
#ifndef PRISM_ENVIRONMENT_TILES_SUM_GLSL
#define PRISM_ENVIRONMENT_TILES_SUM_GLSL

#extension GL_KHR_shader_subgroup_vote : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "cube_map.glsl"
#include "environment_tiles.glsl"
#include "ggx.glsl"

struct TileKernel {
  vec3 n;
  float alpha;          // GGX alpha; 0: the plain cosine (irradiance)
  float horizonRadius;  // sumTileTree: tiles across the horizon larger than this are opened
};

const vec3 kTileLuminance = vec3(0.2126, 0.7152, 0.0722);
const float kTileBright = 8.0;

// acos to 7e-5 (Abramowitz and Stegun 4.4.45).
float fastAcos(float x) {
  const float a = abs(x);
  const float r = sqrt(max(0.0, 1.0 - a)) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
  return x >= 0.0 ? r : kGgxPi - r;
}

// The mean of max(0, c + x) for x spread as a semicircle over [-r, r] (how n.d spreads
// over a disc of angular radius r).
float softClamp(float c, float r) {
  if (c >= r) return c;
  if (c <= -r) return 0.0;
  const float t = -c / r;
  const float root = sqrt(max(0.0, 1.0 - t * t));
  return r * (2.0 / kGgxPi) * (root * root * root / 3.0 - 0.5 * t * (fastAcos(t) - t * root));
}

// Lambert: the integral of max(0, n.d) over the spherical polygon of a tile, exactly: the
// tile is clipped to the hemisphere around n, and each edge (a, b) adds
// angle(a, b) n.normalize(a x b) / 2, the horizon's arc included.
float edgeTerm(vec3 n, vec3 a, vec3 b) {
  const vec3 normal = cross(a, b);
  const float length2 = dot(normal, normal);
  return length2 > 0.0 ? 0.5 * fastAcos(clamp(dot(a, b), -1.0, 1.0)) * dot(n, normal) * inversesqrt(length2) : 0.0;
}

float clampedTileCosine(vec3 n, uint size, uint level, uint face, uint x, uint y) {
  float sum = 0.0;
  vec3 exit = vec3(0.0), entry = vec3(0.0);
  vec3 a = tileCorner(size, level, face, x, y, 3u);
  float na = dot(n, a);
  for (uint corner = 0u; corner < 4u; ++corner) {
    const vec3 b = tileCorner(size, level, face, x, y, corner);
    const float nb = dot(n, b);
    if (na >= 0.0 && nb >= 0.0) {
      sum += edgeTerm(n, a, b);
    } else if (na >= 0.0 || nb >= 0.0) {
      const vec3 p = normalize(a + (na / (na - nb)) * (b - a));  // where the edge meets the horizon
      if (na >= 0.0) {
        sum += edgeTerm(n, a, p);
        exit = p;
      } else {
        sum += edgeTerm(n, p, b);
        entry = p;
      }
    }
    a = b;
    na = nb;
  }
  sum += edgeTerm(n, exit, entry);
  return abs(sum);
}

float kernelLobe(TileKernel k, vec3 l) {
  return k.alpha > 0.0 ? ggxDistribution(max(dot(k.n, normalize(k.n + l)), 0.0), k.alpha) : 1.0;
}

// dOmega of a texel of a `size` face at direction l (its centre): (2 / size)^2 |l_major|^3,
// within ~1e-4 of the exact corner formula for faces of 32 texels and more.
float texelSolidAngle(vec3 l, uint size) {
  const float m = max(max(abs(l.x), abs(l.y)), abs(l.z));
  return 4.0 / float(size * size) * m * m * m;
}

struct TileSum {
  TileKernel k;
  uint size, count;
  vec3 sum;
  float weight;
};

// What the sums need of a tile, and where it stands against the horizon.
struct TileView {
  uint index;  // the tile's number
  vec3 direction;
  float geometricLength, radius, cosine;
  bool below, across;
};

TileView viewTile(TileKernel k, uint count, uint tile) {
  TileView v;
  v.index = tile;
  const uint moments = tileMoments(count, tile);
  const vec3 geometric = vec3(tiles[moments].w, tiles[moments + 1u].w, tiles[moments + 2u].w);
  v.geometricLength = length(geometric);
  v.direction = geometric / max(v.geometricLength, 1e-30);
  v.radius = tiles[tileLight(tile) + 1u].w;
  v.cosine = dot(k.n, v.direction);
  const float sinRadius = min(v.radius, 1.0);  // >= sin(radius): a wider band, never a missed tile
  v.below = v.geometricLength <= 0.0 || v.cosine <= -sinRadius;
  v.across = !v.below && v.cosine < sinRadius;
  return v;
}

uint tileIndex(uint size, uint level, uint face, uint x, uint y) {
  const uint grid = tileGrid(size, level);
  return tileLevelStart(size, level) + (face * grid + y) * grid + x;
}

float tileLuminancePower(uint tile) { return dot(tiles[tileLight(tile)].rgb, kTileLuminance); }

// Adds a tile above or across the horizon; `clamped`: the integral of max(0, n.d) over
// it when across (clampedTileCosine).
void addTile(inout TileSum s, TileView v, float clamped) {
  const vec4 light = tiles[tileLight(v.index)];  // (P, solid angle)
  const vec3 mean = tiles[tileLight(v.index) + 1u].xyz;
  const uint moments = tileMoments(s.count, v.index);
  const vec3 r = tiles[moments].xyz, g = tiles[moments + 1u].xyz, b = tiles[moments + 2u].xyz;
  const float lobe = kernelLobe(s.k, normalize(mean));
  const vec3 cosine = vec3(dot(s.k.n, r), dot(s.k.n, g), dot(s.k.n, b));
  if (!v.across) {
    s.sum += lobe * cosine;
    s.weight += lobe * v.geometricLength * v.cosine;
    return;
  }
  // Where the light sits inside the tile is known from M: a soft clamp of each channel's
  // mean cosine, rescaled by the exact geometric integral over the same soft clamp of
  // the geometric mean cosine (exact for a tile of one radiance).
  const vec3 power = light.rgb;
  const float solidAngle = light.a;
  const float geometricMean = v.geometricLength / solidAngle;
  const float uniformModel =
      softClamp(v.cosine * geometricMean, sqrt(2.0 * max(0.0, 1.0 - geometricMean * geometricMean)));
  const float spread = sqrt(2.0 * max(0.0, 1.0 - dot(mean, mean)));
  const vec3 mc = cosine / max(power, vec3(1e-30));
  const vec3 model = vec3(softClamp(mc.x, spread), softClamp(mc.y, spread), softClamp(mc.z, spread));
  s.sum += lobe * (uniformModel > 1e-3 * geometricMean ? power * model * (clamped / (solidAngle * uniformModel))
                                                       : power * clamped / solidAngle);
  s.weight += lobe * clamped;
}

void addTexels(inout TileSum s, uint face, uint x, uint y) {
  for (uint ty = y * kTileBranch; ty < min(s.size, (y + 1u) * kTileBranch); ++ty) {
    for (uint tx = x * kTileBranch; tx < min(s.size, (x + 1u) * kTileBranch); ++tx) {
      const vec3 l = cubeTexelDirection(face, uvec2(tx, ty), s.size);
      const float nol = dot(s.k.n, l);
      const vec3 radiance = max(texelFetch(tileTexels, ivec3(tx, ty, face), 0).rgb, vec3(0.0));
      if (nol <= 0.0) continue;
      const float weight = kernelLobe(s.k, l) * nol * texelSolidAngle(l, s.size);
      s.sum += radiance * weight;
      s.weight += weight;
    }
  }
}

// sum: sum of L k max(0, n.l) dOmega; weight: the same without L. Every tile of `level`
// as one light at its luminance-weighted mean direction (the fast path, for tiles small
// against the kernel).
void sumTileLevel(TileKernel k, uint size, uint level, out vec3 sum, out float weight) {
  sum = vec3(0.0);
  weight = 0.0;
  const uint grid = tileGrid(size, level);
  const uint start = tileLight(tileLevelStart(size, level));
  for (uint i = start; i < start + tileLight(6u * grid * grid); i += 2u) {
    const vec4 mean = tiles[i + 1u];
    // n.d spreads over the tile as a semicircle of the luminance's spread.
    const float nol = softClamp(dot(k.n, mean.xyz), sqrt(2.0 * max(0.0, 1.0 - dot(mean.xyz, mean.xyz))));
    if (nol <= 0.0) continue;
    const vec4 light = tiles[i];
    const float w = kernelLobe(k, normalize(mean.xyz)) * nol;
    sum += light.rgb * w;
    weight += light.a * w;
  }
}

// Deepest walk: three children kept a level, four pushed at the last.
const uint kTileStackDepth = 3u * kTileMaxLevels + 4u;
shared uint tileStack[gl_WorkGroupSize.x * gl_WorkGroupSize.y * kTileStackDepth];

uint packTile(uint level, uint face, uint x, uint y) { return (level << 28) | (face << 24) | (y << 12) | x; }

// As sumTileLevel from the roots (level `levels`), opening large or bright tiles across
// the horizon. The invocations of a subgroup walk together, opening what any of them
// needs: every tile address is subgroup-uniform, so reads are broadcasts and branches
// do not diverge (on lavapipe several times faster than a walk per invocation).
void sumTileTree(TileKernel k, uint size, uint levels, out vec3 sum, out float weight) {
  TileSum s = TileSum(k, size, tileCount(size, levels), vec3(0.0), 0.0);
  const uint grid = tileGrid(size, levels);
  const uint start = tileLevelStart(size, levels);
  float totalPower = 0.0;
  for (uint root = 0u; root < 6u * grid * grid; ++root) totalPower += tileLuminancePower(start + root);
  const float brightRadiance = kTileBright * totalPower / (4.0 * kGgxPi);
  const uint base = gl_LocalInvocationIndex * kTileStackDepth;
  uint top = 0u;
  for (uint root = 0u; root < 6u * grid * grid; ++root) {
    tileStack[base + top++] = packTile(levels, root / (grid * grid), root % grid, (root / grid) % grid);
    while (top > 0u) {
      const uint packed = subgroupBroadcastFirst(tileStack[base + --top]);
      const uint level = packed >> 28, face = (packed >> 24) & 15u;
      const uint y = (packed >> 12) & 4095u, x = packed & 4095u;
      const TileView v = viewTile(k, s.count, tileIndex(size, level, face, x, y));
      if (subgroupAll(v.below)) continue;
      const bool open = v.across && (v.radius > k.horizonRadius ||
                                     tileLuminancePower(v.index) > brightRadiance * v.geometricLength);
      if (!subgroupAny(open)) {
        if (!v.below) addTile(s, v, v.across ? clampedTileCosine(k.n, size, level, face, x, y) : 0.0);
      } else if (level == 1u) {
        addTexels(s, face, x, y);
      } else {
        const uint childGrid = tileGrid(size, level - 1u);
        for (uint cy = y * kTileBranch; cy < min(childGrid, (y + 1u) * kTileBranch); ++cy) {
          for (uint cx = x * kTileBranch; cx < min(childGrid, (x + 1u) * kTileBranch); ++cx) {
            tileStack[base + top++] = packTile(level - 1u, face, cx, cy);
          }
        }
      }
    }
  }
  sum = s.sum;
  weight = s.weight;
}

#endif
