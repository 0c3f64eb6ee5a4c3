#version 460
// Forward shading (common/forward_shading.glsl): every variant but parallax mapping, which
// writes depth and so has a shader of its own (forward_parallax.frag).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "forward_shading.glsl"
