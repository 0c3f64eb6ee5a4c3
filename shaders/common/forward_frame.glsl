// What the forward pipelines share (passes/forward.cpp): the per-frame constants
// written by "forward.frame" and the per-draw push constants.
#ifndef PRISM_FORWARD_FRAME_GLSL
#define PRISM_FORWARD_FRAME_GLSL

layout(set = 0, binding = 0, std140) uniform Frame {
  mat4 viewProjection;
  vec4 eye;      // xyz camera position, w the specular chain's last mip
  vec4 boxMin;   // box-projected lookups (forward_shading.glsl kBoxProjection): xyz, w 1 when on
  vec4 boxMax;
  vec4 probe;    // xyz where the probe was captured
  uvec4 options; // x diffuse source (0 SH9, 1 irradiance cube), y multi-scatter (0/1), z light count
                 // (x and y are the pipelines' kFeatures too: the shaders read those),
                 // w local probe count (probe_blend.glsl)
  vec4 viewport; // xy the target's size in pixels, z the local specular chain's last mip, w 0 (free)
  vec4 exposure; // x the pre-exposure radiance is written at, y 1 / the global probe's stored scale,
                 // z 1 / the local probes' (ibl/cube_storage.hpp)
} frame;

layout(push_constant) uniform ForwardPush {
  uint draw;         // index into the scene's draw transforms
  uint localProbes;  // the draw's listed local probes (forward_shading.glsl kDrawProbes), 8 bits each
} push;

#endif
