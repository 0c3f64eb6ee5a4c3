#version 460
// Displacement of the tessellated patch: attributes interpolated at the new vertex, which
// moves along its normal by the height map (common/forward_displacement.glsl).
#extension GL_GOOGLE_include_directive : require
#include "forward_frame.glsl"
#include "material.glsl"
#include "forward_displacement.glsl"

// cw: with Vulkan's upper-left domain origin this keeps the mesh's counter-clockwise front faces.
layout(triangles, equal_spacing, cw) in;
layout(set = 0, binding = 2, std140) uniform MaterialBlock {
  Material material;
};
layout(set = 0, binding = 13) uniform sampler2D heightTexture;

layout(location = 0) in vec3 inPosition[];
layout(location = 1) in vec3 inNormal[];
layout(location = 2) in vec2 inUv[];
layout(location = 3) in vec4 inTangent[];
layout(location = 5) in vec3 inObjectPosition[];
layout(location = 6) in vec2 inUv1[];
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 texCoord;
layout(location = 3) out vec4 worldTangent;
layout(location = 4) flat out vec2 displacedSlope;
layout(location = 5) out vec3 objectPosition;
layout(location = 6) out vec2 texCoord1;

void main() {
  const vec3 w = gl_TessCoord;
  const vec3 basePosition = w.x * inPosition[0] + w.y * inPosition[1] + w.z * inPosition[2];
  displacedSlope = displacementSlope(material, inPosition[0], inPosition[1], inPosition[2], inUv[0], inUv[1], inUv[2]);
  worldNormal = normalize(w.x * inNormal[0] + w.y * inNormal[1] + w.z * inNormal[2]);
  texCoord = w.x * inUv[0] + w.y * inUv[1] + w.z * inUv[2];
  texCoord1 = w.x * inUv1[0] + w.y * inUv1[1] + w.z * inUv1[2];
  objectPosition = w.x * inObjectPosition[0] + w.y * inObjectPosition[1] + w.z * inObjectPosition[2];
  worldTangent = vec4(w.x * inTangent[0].xyz + w.y * inTangent[1].xyz + w.z * inTangent[2].xyz, inTangent[0].w);
  worldPosition = displaced(material, heightTexture, basePosition, worldNormal, texCoord);
  gl_Position = frame.viewProjection * vec4(worldPosition, 1.0);
}
