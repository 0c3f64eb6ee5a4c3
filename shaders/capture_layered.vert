#version 460
// Scene geometry into all six faces in one pass without multiview: drawn with six
// instances, instance i goes to layer (face) i through gl_Layer (shaderOutputLayer).
#extension GL_GOOGLE_include_directive : require
#extension GL_ARB_shader_viewport_layer_array : require
#include "capture_push.glsl"
#include "capture_views.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;
layout(location = 4) in vec2 uv1;
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 3) out vec4 worldTangent;
layout(location = 5) out vec3 objectPosition;
layout(location = 6) out vec2 texCoord1;

void main() {
  const uint face = push.faceBase + uint(gl_InstanceIndex);
  const vec4 world = push.model * vec4(position, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(push.model) * normal;
  texCoord = uv;
  texCoord1 = uv1;
  objectPosition = position;
  worldTangent = vec4(mat3(push.model) * tangent.xyz, tangent.w * sign(determinant(mat3(push.model))));
  gl_Position = captureClip(face, world.xyz, push.probeNear.xyz, push.probeNear.w, push.far);
  gl_Layer = int(face);
}
