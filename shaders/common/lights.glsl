// KHR_lights_punctual lights as GpuScene uploads them (scene/gpu_scene.hpp, GpuLight).
#ifndef PRISM_LIGHTS_GLSL
#define PRISM_LIGHTS_GLSL

struct Light {
  vec4 positionType;    // xyz, w 0 directional / 1 point / 2 spot
  vec4 directionRange;  // xyz where it shines, w range (0: unlimited)
  vec4 color;           // rgb colour x intensity
  vec4 cone;            // spot: scale, offset; directional: z the disc's angular radius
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

// Specular of a directional light seen as a disc of angular radius cone.z (a sun), by
// the representative point (Karis, "Real Shading in Unreal Engine 4", 2013): `l` becomes
// the disc's direction nearest the mirror direction r, and the returned factor
// (alpha / alpha')^2, alpha' = alpha + radius / 2, keeps the lobe's energy (a disc of
// angular radius r widens the lobe by r in l, r / 2 in h). 1 for every other light.
float lightDiscSpecular(Light light, vec3 n, vec3 v, float alpha, inout vec3 l) {
  const float radius = light.cone.z;
  if (uint(light.positionType.w) != 0u || radius <= 0.0) return 1.0;
  const vec3 r = reflect(-v, n);
  const float cosAngle = dot(r, l);
  if (cosAngle < cos(radius)) {
    const vec3 across = r - cosAngle * l;  // towards r, perpendicular to the disc's centre
    const float length2 = dot(across, across);
    if (length2 > 1e-12) l = cos(radius) * l + sin(radius) * across * inversesqrt(length2);
  } else {
    l = r;
  }
  const float widened = min(alpha + 0.5 * radius, 1.0);
  return (alpha / widened) * (alpha / widened);
}

#endif
