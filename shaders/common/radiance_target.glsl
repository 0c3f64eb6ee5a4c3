// The colour formats the forward and skybox passes write radiance into
// (passes/radiance_targets.hpp; kColorTarget, a specialization constant of each pipeline):
// 0 RGBA32F, 1 RGBA16F, 2 B10G11R11 UFLOAT. Radiance past a format's largest finite value
// is written as that value: never Inf.
#ifndef PRISM_RADIANCE_TARGET_GLSL
#define PRISM_RADIANCE_TARGET_GLSL

vec3 targetRadiance(vec3 radiance, uint target) {
  if (target == 1u) return min(radiance, vec3(65504.0));
  if (target == 2u) return min(radiance, vec3(65024.0, 65024.0, 64512.0));
  return radiance;
}

#endif
