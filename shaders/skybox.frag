#version 460
#extension GL_GOOGLE_include_directive : require
#include "radiance_target.glsl"
// The environment cube behind the scene: the view ray through each pixel, looked up at
// `lod` (0 sharp; higher mips of the specular chain blur it), plus the disc of a sun that
// was taken out of the environment as a light.
layout(push_constant) uniform SkyboxPush {
  mat4 inverseViewProjection;
  vec4 eyeLod;      // xyz camera position, w lod
  vec4 sunDisc;     // xyz towards the sun, w cos(its angular radius); > 1: no sun
  vec4 sunRadiance; // rgb: illuminance over the disc's solid angle (pre-exposed), w: the cube's texels' factor
                    // (the pre-exposure over the cube's stored scale)
} push;
layout(set = 0, binding = 0) uniform samplerCube environment;
layout(constant_id = 0) const uint kColorTarget = 0;  // radiance_target.glsl

layout(location = 0) in vec2 ndc;
layout(location = 0) out vec4 color;

void main() {
  const vec4 far = push.inverseViewProjection * vec4(ndc, 1.0, 1.0);
  const vec3 direction = far.xyz / far.w - push.eyeLod.xyz;
  const bool sun = dot(normalize(direction), push.sunDisc.xyz) >= push.sunDisc.w;
  const vec3 radiance = push.sunRadiance.w * textureLod(environment, direction, push.eyeLod.w).rgb +
                        (sun ? push.sunRadiance.rgb : vec3(0.0));
  color = vec4(targetRadiance(radiance, kColorTarget), 1.0);
}
