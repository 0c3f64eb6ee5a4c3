#version 460
// Scene geometry into one cube face: the face is faceBase + gl_ViewIndex (0 outside
// multiview), so one shader serves multiview and per-face capture identically.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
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
  const vec4 world = push.model * vec4(position, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(push.model) * normal;
  texCoord = uv;
  texCoord1 = uv1;
  objectPosition = position;
  worldTangent = vec4(mat3(push.model) * tangent.xyz, tangent.w * sign(determinant(mat3(push.model))));
  gl_Position = captureClip(push.faceBase + gl_ViewIndex, world.xyz, push.probeNear.xyz, push.probeNear.w, push.far);
}
