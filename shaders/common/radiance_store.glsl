// How the passes that write a runtime cube store radiance (passes/radiance_store.hpp):
// scaled by the cube's pre-exposure and clamped to its format's largest finite value,
// never Inf, each clamped texel counted. The cube is written without a format qualifier
// (shaderStorageImageWriteWithoutFormat), so one pipeline writes float32 and half cubes.
// The includer defines RADIANCE_STORE_BINDING, the binding of the store's buffer.
#ifndef PRISM_RADIANCE_STORE_GLSL
#define PRISM_RADIANCE_STORE_GLSL

layout(set = 0, binding = RADIANCE_STORE_BINDING, std430) buffer RadianceStore {
  uint clampedTexels;  // counted up by every write past `largest`
  float scale;         // the cube's pre-exposure: it stores radiance x scale
  float largest;       // the format's largest finite value
} radianceStore;

vec4 storedRadiance(vec3 radiance) {
  const vec3 scaled = radiance * radianceStore.scale;
  if (any(greaterThan(scaled, vec3(radianceStore.largest)))) atomicAdd(radianceStore.clampedTexels, 1u);
  return vec4(min(scaled, vec3(radianceStore.largest)), 1.0);
}

#endif
