// The six cube-capture cameras (engine/src/math/capture_camera.cpp): face f looks along
// F with clip x along S and clip y along T; depth is [0, 1] from near to far.
#ifndef PRISM_CAPTURE_VIEWS_GLSL
#define PRISM_CAPTURE_VIEWS_GLSL

const vec3 kFaceForward[6] = vec3[](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1),
                                    vec3(0, 0, -1));
const vec3 kFaceRight[6] = vec3[](vec3(0, 0, -1), vec3(0, 0, 1), vec3(1, 0, 0), vec3(1, 0, 0), vec3(1, 0, 0),
                                  vec3(-1, 0, 0));
const vec3 kFaceDown[6] = vec3[](vec3(0, -1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1), vec3(0, -1, 0),
                                 vec3(0, -1, 0));

vec4 captureClip(uint face, vec3 world, vec3 probe, float near, float far) {
  const vec3 p = world - probe;
  const float z = dot(p, kFaceForward[face]);
  return vec4(dot(p, kFaceRight[face]), dot(p, kFaceDown[face]), z * far / (far - near) - far * near / (far - near), z);
}

#endif
