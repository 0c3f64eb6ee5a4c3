// Cube-map directions per the Vulkan spec's face selection table; the same code as
// engine/src/math/cube_map.cpp. Faces: 0..5 = +X, -X, +Y, -Y, +Z, -Z; (s, t) in [0, 1]
// with s to the right and t down the face image.
#ifndef PRISM_CUBE_MAP_GLSL
#define PRISM_CUBE_MAP_GLSL

vec3 cubeDirection(uint face, vec2 st) {
  const vec2 c = 2.0 * st - 1.0;  // (sc, tc) at |ma| = 1
  vec3 d;
  switch (face) {
    case 0u: d = vec3(1.0, -c.y, -c.x); break;
    case 1u: d = vec3(-1.0, -c.y, c.x); break;
    case 2u: d = vec3(c.x, 1.0, c.y); break;
    case 3u: d = vec3(c.x, -1.0, -c.y); break;
    case 4u: d = vec3(c.x, -c.y, 1.0); break;
    default: d = vec3(-c.x, -c.y, -1.0); break;
  }
  return normalize(d);
}

// Through the centre of texel `texel` of a `size` x `size` face.
vec3 cubeTexelDirection(uint face, uvec2 texel, uint size) {
  return cubeDirection(face, (vec2(texel) + 0.5) / float(size));
}

#endif
