#version 460
// Scene geometry for the forward pass: world position, normal (through the draw's
// inverse-transpose matrix, so non-uniform scale keeps normals right), tangent and uv.
#extension GL_GOOGLE_include_directive : require
#include "forward_frame.glsl"

struct DrawTransform {
  mat4 world;
  mat4 normal;
};
layout(set = 0, binding = 1, std430) readonly buffer DrawTransforms {
  DrawTransform transforms[];
};

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;
layout(location = 4) in vec2 uv1;
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 5) out vec3 objectPosition;  // procedural and volume textures
layout(location = 6) out vec2 texCoord1;       // light maps
layout(location = 3) out vec4 worldTangent;  // w: the bitangent's sign, flipped by mirroring draws
layout(location = 4) flat out vec2 displacedSlope;  // displacement's normal tilt per height gradient: none here

void main() {
  const DrawTransform transform = transforms[push.draw];
  const vec4 world = transform.world * vec4(position, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(transform.normal) * normal;
  texCoord = uv;
  texCoord1 = uv1;
  objectPosition = position;
  displacedSlope = vec2(0.0);
  worldTangent = vec4(mat3(transform.world) * tangent.xyz, tangent.w * transform.normal[3][3]);
  gl_Position = frame.viewProjection * world;
}
