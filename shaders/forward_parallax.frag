#version 460
// Forward shading with parallax mapping (offset, occlusion or relief; kNormalDetail 3-5):
// the uv moves along the view ray into the height field, and the depth of the point hit
// is written, so what sinks into the surface sits behind what stands in front of it.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#define PRISM_PARALLAX 1
#include "forward_shading.glsl"
