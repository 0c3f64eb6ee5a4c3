#version 460
// Environment tiles: sums each block x block tile of one source face into one "light":
// its power P = sum L dOmega, solid angle and luminance-weighted mean direction m (not
// normalised). For a tile of one colour entirely above the horizon, sum L max(0, n.d)
// dOmega = P (n.m) exactly, so wide kernels (cosine, rough GGX) can sum tiles instead
// of texels.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "sh9.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray source;  // a view of the chosen mip, six layers
layout(set = 0, binding = 1, std430) writeonly buffer Tiles {
  vec4 tiles[];  // per tile: (m, spread), (P, solid angle)
};
layout(push_constant) uniform Push {
  uint tileTexels;  // texels per tile side
  uint grid;        // tiles per face side
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  if (id.x >= push.grid || id.y >= push.grid) return;
  const uint size = uint(textureSize(source, 0).x);
  vec3 power = vec3(0.0);
  vec3 weightedDirection = vec3(0.0), plainDirection = vec3(0.0);
  float weight = 0.0, solidAngle = 0.0;
  for (uint y = id.y * push.tileTexels; y < min(size, (id.y + 1u) * push.tileTexels); ++y) {
    for (uint x = id.x * push.tileTexels; x < min(size, (id.x + 1u) * push.tileTexels); ++x) {
      const vec3 d = cubeTexelDirection(id.z, uvec2(x, y), size);
      const float omega = cubeTexelSolidAngle(uvec2(x, y), size);
      const vec3 radiance = max(texelFetch(source, ivec3(x, y, id.z), 0).rgb, vec3(0.0));
      const float w = dot(radiance, vec3(0.2126, 0.7152, 0.0722)) * omega;
      power += radiance * omega;
      weightedDirection += w * d;
      weight += w;
      plainDirection += omega * d;
      solidAngle += omega;
    }
  }
  const vec3 m = weight > 0.0 ? weightedDirection / weight : plainDirection / solidAngle;
  // 1 - |m|^2 is the mean squared distance of the tile's directions from m: the spread
  // of n.d over the tile, which softens the clamp at the horizon (see the convolution).
  const float spread = sqrt(1.5 * max(0.0, 1.0 - dot(m, m)));
  const uint tile = (id.z * push.grid + id.y) * push.grid + id.x;
  tiles[2u * tile] = vec4(m, spread);
  tiles[2u * tile + 1u] = vec4(power, solidAngle);
}
