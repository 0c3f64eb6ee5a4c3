#version 460
// Equirect or sphere-map image -> mip 0 of a cube (one invocation a texel, z = face).
// Filtered: the source mip is chosen from how many source texels one cube texel covers,
// so downsampling does not alias; equirect u wraps (REPEAT sampler), so no seam.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "environment_mapping.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2D source;  // with its mip chain
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray cube;
layout(push_constant) uniform Push {
  uint mapping;  // kLayoutEquirect or kLayoutSphereMap
  uint size;    // cube face size
} push;

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  if (id.x >= push.size || id.y >= push.size) return;
  const float size = float(push.size);
  const vec2 st = (vec2(id.xy) + 0.5) / size;
  const vec2 uv = environmentUv(push.mapping, cubeDirection(id.z, st));
  // Footprint: where the neighbouring cube texels land in the source.
  vec2 dx = environmentUv(push.mapping, cubeDirection(id.z, st + vec2(1.0 / size, 0.0))) - uv;
  vec2 dy = environmentUv(push.mapping, cubeDirection(id.z, st + vec2(0.0, 1.0 / size))) - uv;
  if (push.mapping == kLayoutEquirect) {
    dx.x -= round(dx.x);  // across the wrap seam
    dy.x -= round(dy.x);
  }
  const vec2 texels = vec2(textureSize(source, 0));
  const float footprint = max(length(dx * texels), length(dy * texels));
  const float lod = max(0.0, log2(max(footprint, 1e-6)));
  imageStore(cube, ivec3(id), vec4(textureLod(source, uv, lod).rgb, 1.0));
}
