#version 460
// Irradiance cube, E(n) = sum L max(0, n.l) dOmega, from the tile tree's roots
// (environment_tiles_sum.glsl): exact (n.M per channel) for tiles above the horizon;
// tiles across it are opened when large or bright.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 0, std430) readonly buffer Tiles {
  vec4 tiles[];
};
layout(set = 0, binding = 1) uniform sampler2DArray tileTexels;  // the tree's mip of the source
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "environment_tiles_sum.glsl"

layout(set = 0, binding = 2) uniform writeonly image2DArray irradiance;
#define RADIANCE_STORE_BINDING 3
#include "radiance_store.glsl"
layout(push_constant) uniform Push {
  float horizonRadius;
  uint sourceSize;
  uint levels;
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(irradiance).x);
  if (id.x >= size || id.y >= size) return;
  const TileKernel kernel = TileKernel(cubeTexelDirection(id.z, id.xy, size), 0.0, push.horizonRadius);
  vec3 sum;
  float weight;
  sumTileTree(kernel, push.sourceSize, push.levels, sum, weight);
  imageStore(irradiance, ivec3(id), storedRadiance(sum));
}
