#version 460
// Mip i from mip i-1 of a 2D, array or cube texture (z = layer), each texel the average
// of the texels of mip i-1 it covers. 2D and arrays: one bilinear tap at the centre of
// each 2x2 block, the exact box filter for even sizes. Cubes: each covered texel weighted
// by its solid angle (and by the share of it the texel covers, for odd sizes), so every
// level's integral over the sphere is the level above's: a small sun keeps its energy.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2DArray source;  // a view of mip i-1, all layers
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray target;  // mip i
layout(push_constant) uniform Push {
  uint cube;  // 1: weight by solid angle
} push;

// The solid angle of the face rectangle [a0, a1] x [b0, b1] (face coordinates in [-1, 1],
// at distance 1): the integral of (1 + a^2 + b^2)^(-3/2), 3 x 3 Gauss-Legendre. Only
// arithmetic: exact to a few parts in 1e6 for the largest texels, and the weights only
// need to be right relative to each other.
float rectangleSolidAngle(vec2 lo, vec2 hi) {
  const float nodes[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  const float weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const vec2 centre = 0.5 * (lo + hi), extent = 0.5 * (hi - lo);
  float sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const vec2 p = centre + extent * vec2(nodes[i], nodes[j]);
      const float r2 = 1.0 + dot(p, p);
      sum += weights[i] * weights[j] / (r2 * sqrt(r2));
    }
  }
  return sum * extent.x * extent.y;
}

void main() {
  const ivec3 id = ivec3(gl_GlobalInvocationID);
  const ivec2 size = imageSize(target).xy;
  if (any(greaterThanEqual(id.xy, size))) return;
  if (push.cube == 0u) {
    const vec2 uv = (vec2(id.xy) + 0.5) / vec2(size);
    imageStore(target, id, textureLod(source, vec3(uv, float(id.z)), 0.0));
    return;
  }
  const ivec2 sourceSize = textureSize(source, 0).xy;
  const vec2 ratio = vec2(sourceSize) / vec2(size);
  const vec2 lo = vec2(id.xy) * ratio, hi = vec2(id.xy + 1) * ratio;  // in source texels
  vec4 sum = vec4(0.0);
  float weight = 0.0;
  for (int y = int(floor(lo.y)); y < int(ceil(hi.y)); ++y) {
    for (int x = int(floor(lo.x)); x < int(ceil(hi.x)); ++x) {
      // The part of source texel (x, y) this texel covers, in face coordinates.
      const vec2 from = max(vec2(x, y), lo), to = min(vec2(x + 1, y + 1), hi);
      const float w = rectangleSolidAngle(2.0 * from / vec2(sourceSize) - 1.0, 2.0 * to / vec2(sourceSize) - 1.0);
      sum += w * texelFetch(source, ivec3(x, y, id.z), 0);
      weight += w;
    }
  }
  imageStore(target, id, sum / weight);
}
