#version 460
// Irradiance cube by direct cosine convolution: each output texel with normal n sums
// L(d) max(0, n.d) dOmega over every texel of one (small) mip of the source cube.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "sh9.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray source;  // a view of the chosen mip, six layers
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray irradiance;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  const uint size = uint(imageSize(irradiance).x);
  if (id.x >= size || id.y >= size) return;
  const vec3 n = cubeTexelDirection(id.z, id.xy, size);
  const uint sourceSize = uint(textureSize(source, 0).x);
  vec3 sum = vec3(0.0);
  for (uint face = 0u; face < 6u; ++face) {
    for (uint y = 0u; y < sourceSize; ++y) {
      for (uint x = 0u; x < sourceSize; ++x) {
        const vec3 d = cubeTexelDirection(face, uvec2(x, y), sourceSize);
        const float cosine = dot(n, d);
        if (cosine <= 0.0) continue;
        sum += texelFetch(source, ivec3(x, y, face), 0).rgb * (cosine * cubeTexelSolidAngle(uvec2(x, y), sourceSize));
      }
    }
  }
  imageStore(irradiance, ivec3(id), vec4(sum, 1.0));
}
