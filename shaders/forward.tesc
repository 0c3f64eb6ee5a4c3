#version 460
// Tessellation factors for displacement: each edge is split so its pieces are about
// displacementEdgePixels long on screen. A factor depends only on its edge's two
// endpoints, so the two triangles sharing an edge split it the same way (no cracks).
#extension GL_GOOGLE_include_directive : require
#include "forward_frame.glsl"
#include "material.glsl"

layout(vertices = 3) out;
layout(set = 0, binding = 2, std140) uniform MaterialBlock {
  Material material;
};

layout(location = 0) in vec3 inPosition[];
layout(location = 1) in vec3 inNormal[];
layout(location = 2) in vec2 inUv[];
layout(location = 3) in vec4 inTangent[];
layout(location = 5) in vec3 inObjectPosition[];
layout(location = 6) in vec2 inUv1[];
layout(location = 0) out vec3 outPosition[];
layout(location = 1) out vec3 outNormal[];
layout(location = 2) out vec2 outUv[];
layout(location = 3) out vec4 outTangent[];
layout(location = 5) out vec3 outObjectPosition[];
layout(location = 6) out vec2 outUv1[];

vec2 toPixels(vec3 p) {
  const vec4 clip = frame.viewProjection * vec4(p, 1.0);
  return clip.xy / max(clip.w, 1e-3) * 0.5 * frame.viewport.xy;
}

float edgeFactor(vec3 a, vec3 b) {
  return clamp(length(toPixels(a) - toPixels(b)) / max(material.displacement.z, 1.0), 1.0, 64.0);
}

void main() {
  outPosition[gl_InvocationID] = inPosition[gl_InvocationID];
  outNormal[gl_InvocationID] = inNormal[gl_InvocationID];
  outUv[gl_InvocationID] = inUv[gl_InvocationID];
  outTangent[gl_InvocationID] = inTangent[gl_InvocationID];
  outObjectPosition[gl_InvocationID] = inObjectPosition[gl_InvocationID];
  outUv1[gl_InvocationID] = inUv1[gl_InvocationID];
  if (gl_InvocationID == 0) {
    // Outer level i is the edge opposite vertex i.
    gl_TessLevelOuter[0] = edgeFactor(inPosition[1], inPosition[2]);
    gl_TessLevelOuter[1] = edgeFactor(inPosition[2], inPosition[0]);
    gl_TessLevelOuter[2] = edgeFactor(inPosition[0], inPosition[1]);
    gl_TessLevelInner[0] = max(gl_TessLevelOuter[0], max(gl_TessLevelOuter[1], gl_TessLevelOuter[2]));
  }
}
