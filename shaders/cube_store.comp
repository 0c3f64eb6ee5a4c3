#version 460
// A cube's mip 0 stored into a runtime cube of another format or pre-exposure (the
// specular chain's level 0, the unfiltered environment): texel for texel, through
// radiance_store.glsl's scale and clamp.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray source;  // mip 0, six layers
layout(set = 0, binding = 1) uniform writeonly image2DArray target;
#define RADIANCE_STORE_BINDING 2
#include "radiance_store.glsl"

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(target).x);
  if (id.x >= size || id.y >= size) return;
  imageStore(target, ivec3(id), storedRadiance(texelFetch(source, ivec3(id), 0).rgb));
}
