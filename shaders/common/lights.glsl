// KHR_lights_punctual lights as GpuScene uploads them (scene/gpu_scene.hpp, GpuLight).
#ifndef PRISM_LIGHTS_GLSL
#define PRISM_LIGHTS_GLSL

struct Light {
  vec4 positionType;    // xyz, w 0 directional / 1 point / 2 spot
  vec4 directionRange;  // xyz where it shines, w range (0: unlimited)
  vec4 color;           // rgb colour x intensity
  vec4 cone;            // spot: scale, offset
};

// The direction towards the light and the radiance-scale it delivers at `position`
// (intensity / distance^2 with the glTF range window, times the spot cone).
vec3 lightIncoming(Light light, vec3 position, out vec3 toLight) {
  const uint type = uint(light.positionType.w);
  if (type == 0u) {
    toLight = -light.directionRange.xyz;
    return light.color.rgb;
  }
  const vec3 offset = light.positionType.xyz - position;
  const float distance2 = max(dot(offset, offset), 1e-8);
  toLight = offset * inversesqrt(distance2);
  float attenuation = 1.0 / distance2;
  const float range = light.directionRange.w;
  if (range > 0.0) {
    const float ratio = distance2 / (range * range);
    attenuation *= clamp(1.0 - ratio * ratio, 0.0, 1.0);
  }
  if (type == 2u) {
    const float cd = dot(light.directionRange.xyz, -toLight);
    const float spot = clamp(cd * light.cone.x + light.cone.y, 0.0, 1.0);
    attenuation *= spot * spot;
  }
  return light.color.rgb * attenuation;
}

#endif
