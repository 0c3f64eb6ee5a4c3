#version 460
// forward.vert for pre-tessellated meshes: each vertex moves along its normal by the
// height map (common/forward_displacement.glsl); the fragment shader shades the displaced
// facets' own normals.
#extension GL_GOOGLE_include_directive : require
#include "forward_frame.glsl"
#include "material.glsl"
#include "forward_displacement.glsl"

struct DrawTransform {
  mat4 world;
  mat4 normal;
};
layout(set = 0, binding = 1, std430) readonly buffer DrawTransforms {
  DrawTransform transforms[];
};
layout(set = 0, binding = 2, std140) uniform MaterialBlock {
  Material material;
};
layout(set = 0, binding = 13) uniform sampler2D heightTexture;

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
layout(location = 3) out vec4 worldTangent;
layout(location = 4) flat out vec2 displacedSlope;  // unused: the fragment shader takes the facets' normals

void main() {
  const DrawTransform transform = transforms[push.draw];
  const vec3 basePosition = (transform.world * vec4(position, 1.0)).xyz;
  displacedSlope = vec2(0.0);
  worldNormal = mat3(transform.normal) * normal;
  texCoord = uv;
  texCoord1 = uv1;
  objectPosition = position;
  worldTangent = vec4(mat3(transform.world) * tangent.xyz, tangent.w * transform.normal[3][3]);
  worldPosition = displaced(material, heightTexture, basePosition, worldNormal, uv);
  gl_Position = frame.viewProjection * vec4(worldPosition, 1.0);
}
