#version 460
// Equirect or sphere-map image -> mip 0 of a cube (one invocation a texel, z = face).
// Equirect: each cube texel is the exact solid-angle-weighted average of the source pixels
// it overlaps (common/equirect_overlap.glsl), so the cube's integral over the sphere is
// the source's and a small sun keeps its energy wherever it falls. Sphere map: filtered,
// each cube texel's footprint in the source (where its neighbours land) picks the mip
// from the footprint's short side and spreads up to 16 taps along its long side, so
// downsampling neither aliases nor over-blurs at the rim.
#extension GL_GOOGLE_include_directive : require
#include "cube_map.glsl"
#include "environment_mapping.glsl"
#include "equirect_overlap.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2D source;  // with its mip chain
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray cube;
layout(push_constant) uniform Push {
  uint mapping;  // kLayoutEquirect or kLayoutSphereMap
  uint size;    // cube face size
} push;

// The footprint is the parallelogram spanned by dx and dy (in source uv); its ellipse's
// axes are the singular vectors of [dx dy], from the eigenvalues of J J^T.
vec3 filteredSample(vec2 uv, vec2 dx, vec2 dy) {
  const vec2 texels = vec2(textureSize(source, 0));
  const vec2 ax = dx * texels, ay = dy * texels;
  const float a = ax.x * ax.x + ay.x * ay.x, b = ax.x * ax.y + ay.x * ay.y, c = ax.y * ax.y + ay.y * ay.y;
  const float root = sqrt(0.25 * (a - c) * (a - c) + b * b);
  const float major2 = 0.5 * (a + c) + root, minor2 = max(0.5 * (a + c) - root, 0.0);
  vec2 axis = abs(a) >= abs(c) ? vec2(major2 - c, b) : vec2(b, major2 - a);
  axis = dot(axis, axis) > 1e-12 ? normalize(axis) : vec2(1.0, 0.0);
  const float majorLength = sqrt(major2), minorLength = max(sqrt(minor2), 1e-6);
  const float taps = clamp(ceil(majorLength / minorLength), 1.0, 16.0);
  const float lod = max(0.0, log2(max(minorLength, majorLength / 16.0)));
  const vec2 span = axis * majorLength / texels;  // the long axis, back in uv
  vec3 sum = vec3(0.0);
  for (float i = 0.0; i < taps; i += 1.0) {
    sum += textureLod(source, uv + span * ((i + 0.5) / taps - 0.5), lod).rgb;
  }
  return sum / taps;
}

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  if (id.x >= push.size || id.y >= push.size) return;
  if (push.mapping == kLayoutEquirect) {
    imageStore(cube, ivec3(id), vec4(equirectTexelAverage(source, id.z, id.xy, push.size), 1.0));
    return;
  }
  const float size = float(push.size);
  const vec2 st = (vec2(id.xy) + 0.5) / size;
  const vec2 uv = environmentUv(push.mapping, cubeDirection(id.z, st));
  // Footprint: where the neighbouring cube texels land in the source.
  vec2 dx = environmentUv(push.mapping, cubeDirection(id.z, st + vec2(1.0 / size, 0.0))) - uv;
  vec2 dy = environmentUv(push.mapping, cubeDirection(id.z, st + vec2(0.0, 1.0 / size))) - uv;
  imageStore(cube, ivec3(id), vec4(filteredSample(uv, dx, dy), 1.0));
}
