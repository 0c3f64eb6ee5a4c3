#version 460
// GGX-prefiltered radiance for a rough level of the specular chain by quadrature over
// one level of the tile tree (environment_tiles_sum.glsl) whose tiles are small against
// the lobe. No sampling: no noise, no aliasing, small bright lights land where they are.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 0, std430) readonly buffer Tiles {
  vec4 tiles[];
};
layout(set = 0, binding = 1) uniform sampler2DArray tileTexels;  // the tree's mip of the environment
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "environment_tiles_sum.glsl"

layout(set = 0, binding = 2) uniform writeonly image2DArray target;  // this level
#define RADIANCE_STORE_BINDING 3
#include "radiance_store.glsl"
layout(push_constant) uniform Push {
  float roughness;
  uint sourceSize;  // of the tree's mip
  uint level;       // the tree level summed
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(target).x);
  if (id.x >= size || id.y >= size) return;
  const TileKernel kernel =
      TileKernel(cubeTexelDirection(id.z, id.xy, size), max(push.roughness * push.roughness, 1e-4), 0.0);
  vec3 sum;
  float weight;
  sumTileLevel(kernel, push.sourceSize, push.level, sum, weight);
  imageStore(target, ivec3(id), storedRadiance(sum / max(weight, 1e-12)));
}
