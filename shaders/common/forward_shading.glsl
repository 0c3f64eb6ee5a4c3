// The forward pass's fragment shading (see forward.frag and forward_parallax.frag, which
// include it), one material variant per pipeline:
//   0 metal/rough: glTF PBR lit by the probe (split-sum specular with multi-scatter
//     compensation, SH9 or irradiance-cube diffuse) and by punctual lights;
//   1 transmissive: the same, with Fresnel-weighted refraction (KHR_materials_transmission,
//     _volume, _ior, _dispersion);
//   2 classic: I = I_amb + I_diff + I_spec + I_refl + I_tran (ShadingModel::Classic).
// PRISM_PARALLAX: the parallax variants, which move the uv along the view ray and (POM,
// relief) write the depth of the point they hit.
#include "forward_frame.glsl"
#include "ggx.glsl"
#include "lights.glsl"
// The material.glsl kHas* textures this pipeline's materials may have (MaterialInfo::textures).
layout(constant_id = 6) const uint kTextures = 0xFFFu;
#define PRISM_TEXTURE_VARIANT
#define PRISM_SURFACE_PATTERNS
#include "material.glsl"
#include "optics.glsl"
#include "surface_normal.glsl"

layout(constant_id = 0) const uint kVariant = 0;
// What tilts the shading normal: 0 nothing, 1 a normal or height map (bump, or the
// tessellated displacement's), 2 vertex displacement (the displaced facets), 3-5 parallax
// offset, parallax occlusion and relief mapping. A constant, so materials without detail
// pay nothing for it.
layout(constant_id = 1) const uint kNormalDetail = 0;
const uint kParallaxOffset = 3u, kParallaxOcclusion = 4u, kRelief = 5u;  // forward_parallax.frag only
// alphaMode: 0 opaque (alpha written as 1), 1 MASK cut out below the cutoff, 2 MASK as alpha
// to coverage (under MSAA: the pipeline turns the alpha written into sample coverage),
// 3 BLEND (alpha written for the pipeline's over blend).
layout(constant_id = 2) const uint kAlphaMask = 0;
// Which surface textures the variant samples: bit 0 procedural patterns, 1 volume
// textures, 2 light maps, 3 specular colour maps, 4 transmission and thickness maps (none:
// compiled out).
layout(constant_id = 3) const uint kSurfaceTextures = 0;
const uint kPatterns = 1u, kVolumes = 2u, kLightMaps = 4u, kSpecularColorMaps = 8u, kTransmissionMaps = 16u;
// What the frame and the material use beyond the above (ForwardPass's variant key): code a
// draw does not use is compiled out, not branched over, since a CPU device such as
// lavapipe pays for every branch's code per fragment whether taken or not. Bits: 0 local
// probes blended over the global one, 1 punctual lights, 2 disc (sun) lights among them,
// 3 dispersion (one IOR per colour channel), 4 diffuse from the irradiance cube (else
// SH9), 5 multi-scatter compensation, 6 box-projected lookups of the global probe, 7 a
// double-sided material (else every fragment is a front face: back faces are culled), 8 a
// thin-walled transmissive one (no volume to refract into).
layout(constant_id = 4) const uint kFeatures = 0;
const uint kLocalProbes = 1u, kPunctualLights = 2u, kDiscLights = 4u, kDispersion = 8u;
const uint kIrradianceCube = 16u, kMultiScatter = 32u, kBoxProjection = 64u, kDoubleSided = 128u;
const uint kThinWalled = 256u;
// ForwardDebugView (0 none): what the pipeline writes instead of shading.
layout(constant_id = 5) const uint kDebugView = 0;
// The colour target's format (radiance_target.glsl).
layout(constant_id = 8) const uint kColorTarget = 0;
#include "radiance_target.glsl"
// The local probes this draw blends (ForwardPass's per-draw list, kLocalProbes only): the
// kDrawProbes whose influence boxes overlap its bounds, indices in push.localProbes, or
// kSearchEveryProbe (more overlap it): every probe of the frame is searched (probe_blend.glsl).
layout(constant_id = 7) const uint kDrawProbes = 0;
const uint kSearchEveryProbe = 5u;
const uint kMetalRough = 0, kTransmissive = 1, kClassic = 2;
const float kPi = 3.14159265358979;

layout(set = 0, binding = 2, std140) uniform MaterialBlock {
  Material material;  // this draw's
};
layout(set = 0, binding = 3, std430) readonly buffer Lights {
  Light lights[];
};
layout(set = 0, binding = 4, std140) uniform ShCoefficients {
  vec4 sh[9];
};
layout(set = 0, binding = 5) uniform samplerCube specularCube;
layout(set = 0, binding = 6) uniform samplerCube irradianceCube;
layout(set = 0, binding = 7) uniform sampler2D brdfLut;
layout(set = 0, binding = 8) uniform sampler2D baseColorTexture;
layout(set = 0, binding = 9) uniform sampler2D metallicRoughnessTexture;
layout(set = 0, binding = 10) uniform sampler2D occlusionTexture;
layout(set = 0, binding = 11) uniform sampler2D emissiveTexture;
layout(set = 0, binding = 12) uniform sampler2D normalTexture;
layout(set = 0, binding = 13) uniform sampler2D heightTexture;
layout(set = 0, binding = 14) uniform sampler2D specularTexture;
layout(set = 0, binding = 15) uniform sampler2D lightMapTexture;
layout(set = 0, binding = 16) uniform sampler3D volumeTexture;
layout(set = 0, binding = 17) uniform sampler2D specularColorTexture;
layout(set = 0, binding = 18) uniform sampler2D transmissionTexture;
layout(set = 0, binding = 19) uniform sampler2D thicknessTexture;
layout(set = 0, binding = 20) uniform samplerCubeArray localSpecular;
layout(set = 0, binding = 21) uniform samplerCubeArray localIrradiance;
struct LocalProbe {
  vec4 influenceMin;   // xyz, w blend distance
  vec4 influenceMax;   // xyz, w priority
  vec4 projectionMin;  // xyz, w 1: box-projected lookups
  vec4 projectionMax;  // xyz, w the cube of its live version
  vec4 position;       // xyz where it was captured
};
layout(set = 0, binding = 22, std430) readonly buffer LocalProbes {
  LocalProbe localProbes[];  // frame.options.w of them
};
#include "probe_blend.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 texCoord;
layout(location = 3) in vec4 worldTangent;
layout(location = 4) flat in vec2 displacedSlope;  // displacement: scale / world length of a uv unit along T, B
layout(location = 5) in vec3 objectPosition;
layout(location = 6) in vec2 texCoord1;
layout(location = 0) out vec4 color;

// Where the material's textures are read: texCoord, or where parallax mapping's view ray
// meets the height field.
vec2 shadingUv;

// The light map's multiplier on diffuse lighting (1 without one).
vec3 lightMapFactor(Material m) {
  if ((kSurfaceTextures & kLightMaps) == 0u || !hasTexture(m, kHasLightMap)) return vec3(1.0);
  return m.lightMap.rgb * texture(lightMapTexture, transformedUv(texCoord1, m.lightMapTransform, m.lightMap.w)).rgb;
}

// Parallax self-shadowing: how much of a punctual light toward `l` reaches the hit point
// (1 without parallax or with self-shadowing off).
float heightFieldShadow(Material m, vec3 l);

// A probe's direction for a lookup from `position`: where the ray hits the box
// [boxMin, boxMax] as seen from the probe at `probe` (parallax correction).
vec3 boxProjected(vec3 direction, vec3 position, vec3 boxMin, vec3 boxMax, vec3 probe) {
  const vec3 far = max((boxMax - position) / direction, (boxMin - position) / direction);
  const float t = min(min(far.x, far.y), far.z);
  return position + direction * t - probe;
}

// The global probe's direction: the direction itself, or box-projected.
vec3 probeDirection(vec3 direction, vec3 position) {
  if ((kFeatures & kBoxProjection) == 0u) return direction;
  return boxProjected(direction, position, frame.boxMin.xyz, frame.boxMax.xyz, frame.probe.xyz);
}

vec3 localDirection(LocalProbe p, vec3 direction, vec3 position) {
  if (p.projectionMin.w < 0.5) return direction;
  return boxProjected(direction, position, p.projectionMin.xyz, p.projectionMax.xyz, p.position.xyz);
}

// The local probes' blend at `position`; the shaded point's is found once a fragment
// (specular and diffuse both ask for it).
ProbeBlend shadedPointBlend;
bool shadedPointBlendFound = false;
ProbeBlend blendAt(vec3 position) {
  if (position != worldPosition) return drawBlend(position);  // refraction's exit points
  if (!shadedPointBlendFound) {
    shadedPointBlend = drawBlend(worldPosition);
    shadedPointBlendFound = true;
  }
  return shadedPointBlend;
}

// Prefiltered radiance: the chain's mip for `roughness` is roughness x last mip
// (math/ggx.hpp mipForRoughness), blended over the local probes around `position`.
vec3 prefiltered(vec3 direction, vec3 position, float roughness) {
  const float lod = roughness * frame.eye.w;
  const float global = frame.exposure.y;  // the cubes' stored scales undone
  if ((kFeatures & kLocalProbes) == 0u)
    return global * textureLod(specularCube, probeDirection(direction, position), lod).rgb;
  const ProbeBlend blend = blendAt(position);
  vec3 sum = vec3(0.0);
  if (blend.environment > 0.0)
    sum = blend.environment * global * textureLod(specularCube, probeDirection(direction, position), lod).rgb;
  for (uint i = 0u; i < blend.count; ++i) {
    const LocalProbe p = localProbes[blend.probe[i]];
    const vec4 lookup = vec4(localDirection(p, direction, position), p.projectionMax.w);
    sum += blend.weight[i] * frame.exposure.z * textureLod(localSpecular, lookup, roughness * frame.viewport.z).rgb;
  }
  return sum;
}

vec3 globalIrradiance(vec3 n);

// Irradiance E(n) at the shaded point; a white furnace (L = 1) gives pi.
vec3 irradiance(vec3 n) {
  if ((kFeatures & kLocalProbes) == 0u) return globalIrradiance(n);
  const ProbeBlend blend = blendAt(worldPosition);
  vec3 sum = blend.environment > 0.0 ? blend.environment * globalIrradiance(n) : vec3(0.0);
  for (uint i = 0u; i < blend.count; ++i) {
    const vec4 lookup = vec4(n, localProbes[blend.probe[i]].projectionMax.w);
    sum += blend.weight[i] * frame.exposure.z * textureLod(localIrradiance, lookup, 0.0).rgb;
  }
  return sum;
}

vec3 globalIrradiance(vec3 n) {
  if ((kFeatures & kIrradianceCube) != 0u) return frame.exposure.y * textureLod(irradianceCube, n, 0.0).rgb;
  const float a0 = kPi, a1 = 2.0 * kPi / 3.0, a2 = kPi / 4.0;
  vec3 e = a0 * 0.282095 * sh[0].rgb;
  e += a1 * 0.488603 * (n.y * sh[1].rgb + n.z * sh[2].rgb + n.x * sh[3].rgb);
  e += a2 * (1.092548 * (n.x * n.y * sh[4].rgb + n.y * n.z * sh[5].rgb + n.x * n.z * sh[7].rgb) +
             0.315392 * (3.0 * n.z * n.z - 1.0) * sh[6].rgb + 0.546274 * (n.x * n.x - n.y * n.y) * sh[8].rgb);
  return max(e, vec3(0.0));
}

// Light refracted into a solid object at `position` (normal n) along `inside`, modelled as
// a sphere `thickness` wide touching the surface there. Every chord of a sphere meets the
// surface at the same angle, so each interface reflects the same R (the entry Fresnel, by
// reciprocity) and transmits 1 - R: the k-th exit carries (1 - R) R^k, refracted out where
// the ray has bounced k times inside, absorbed over k + 1 chords. kInternalExits exits
// are looked up; the last also takes what the later ones would carry, so a white furnace
// stays exactly white. Returns the sum, per unit of light that entered.
const int kInternalExits = 4;
vec3 solidTransmission(vec3 inside, vec3 position, vec3 n, float ior, float thickness, float weight,
                       float roughness, vec3 sigma) {
  const float radius = 0.5 * thickness;
  const vec3 centre = position - n * radius;
  const float cosInside = max(dot(inside, -n), 0.0);
  const float chord = 2.0 * radius * cosInside;
  const float reflectance = fresnelDielectric(cosInside, ior) * weight;  // from inside, at every exit
  const vec3 absorbed = exp(-sigma * chord);
  vec3 direction = inside, point = position, carried = vec3(1.0 - reflectance), sum = vec3(0.0);
  // Not unrolled (nor are the dispersion channels and parallax's marches): lavapipe keeps
  // a bounded amount of compiled fragment code a context and compiles again what it drops;
  // copies of a cube lookup made these the largest shaders.
  [[dont_unroll]] for (int k = 0; k < kInternalExits; ++k) {
    point += direction * chord;
    carried *= absorbed;
    const vec3 exitNormal = normalize(point - centre);
    const vec3 leaving = refract(direction, -exitNormal, ior);
    const vec3 share = k + 1 < kInternalExits ? carried : carried / max(1.0 - reflectance, 1e-6);
    if (dot(leaving, leaving) > 0.0) sum += share * prefiltered(leaving, point, roughness);
    direction = reflect(direction, exitNormal);
    carried *= reflectance;
  }
  return sum;
}

// Radiance transmitted to the eye through the surface, per unit that is not reflected at
// it (`roughness` already scaled by the IOR: transmissionRoughness): thin-walled (thickness 0) objects pass the view ray straight on, solid ones refract
// it in and out (solidTransmission), with Beer-Lambert absorption over the path. With
// dispersion each channel takes its own IOR. Seen from inside (a back face), one
// interface refracts it out, or reflects it back.
vec3 transmitted(Material m, vec3 v, vec3 n, bool entering, float roughness, float thickness, float weight) {
  const vec3 iors = dispersionIors(m.transmission.y, m.transmission.w);
  const vec3 sigma = m.attenuation.w > 0.0 ? -log(max(m.attenuation.rgb, vec3(1e-4))) / m.attenuation.w : vec3(0.0);
  const int channels = (kFeatures & kDispersion) != 0u && m.transmission.w > 0.0 ? 3 : 1;
  vec3 result = vec3(0.0);
  const bool thinWalled = (kFeatures & kThinWalled) != 0u;
  [[dont_unroll]] for (int c = 0; c < channels; ++c) {
    const float ior = iors[channels == 3 ? c : 1];
    // One lookup when the ray goes straight through (thin-walled), reflects (total internal
    // reflection) or refracts out (seen from inside); the sphere model's exits when it
    // enters a solid. One lookup for the three cases, not three: lavapipe runs them all.
    vec3 single = -v, inside = vec3(0.0);
    bool solid = false;
    if (!(thinWalled || thickness == 0.0) || !entering) {
      inside = refract(-v, n, entering ? 1.0 / ior : ior);
      if (dot(inside, inside) == 0.0) {
        single = reflect(-v, n);
      } else if (entering) {
        solid = true;
      } else {
        single = inside;
      }
    }
    vec3 radiance = prefiltered(single, worldPosition, roughness);
    if (!thinWalled && solid)
      radiance = solidTransmission(inside, worldPosition, n, ior, thickness, weight, roughness, sigma);
    if (channels == 3) {
      result[c] = radiance[c];
    } else {
      result = radiance;
    }
  }
  return result;
}

float maxComponent(vec3 v) { return max(v.r, max(v.g, v.b)); }

// How rough transmission blurs: the lobe's roughness scaled by the IOR, as
// KHR_materials_volume's reference (the glTF sample viewer, Filament) has it: nothing at
// IOR 1 (no refraction, nothing to spread), the whole roughness from IOR 1.5 on.
float transmissionRoughness(float roughness, float ior) { return roughness * clamp(2.0 * ior - 2.0, 0.0, 1.0); }

// KHR_materials_transmission's factor x transmissionTexture (red) and KHR_materials_volume's
// thickness x thicknessTexture (green).
vec2 transmissionAndThickness(Material m) {
  vec2 result = m.transmission.xz;
  if ((kSurfaceTextures & kTransmissionMaps) == 0u) return result;
  if (hasTexture(m, kHasTransmission))
    result.x *= texture(transmissionTexture, transformedUv(shadingUv, m.transmissionTransform, m.transmissionMaps.x)).r;
  if (hasTexture(m, kHasThickness))
    result.y *= texture(thicknessTexture, transformedUv(shadingUv, m.thicknessTransform, m.transmissionMaps.y)).g;
  return result;
}

// The split-sum share of the environment a lobe with this f0 reflects: f0 A + B from the
// LUT, and with multi-scatter compensation f0 (1 / (A + B) - 1) of it more (the energy a
// white lobe loses to single scattering, tinted by f0), so a white metal reflects all.
vec3 reflectedShare(vec3 f0, vec2 ab) {
  const vec3 single = f0 * ab.x + ab.y;
  if ((kFeatures & kMultiScatter) == 0u) return single;
  return single * (1.0 + f0 * (1.0 / max(ab.x + ab.y, 1e-4) - 1.0));
}

// The specular map's greyscale multiplier (KHR_materials_specular: factor x texture alpha).
float specularWeight(Material m) {
  float weight = m.alpha.y;
  if (hasTexture(m, kHasSpecular))
    weight *= texture(specularTexture, transformedUv(shadingUv, m.specularTransform, m.alpha.z)).a;
  return weight;
}

// KHR_materials_specular's colour: factor x texture (rgb).
vec3 specularTint(Material m) {
  vec3 tint = m.specularColor.rgb;
  if ((kSurfaceTextures & kSpecularColorMaps) != 0u && hasTexture(m, kHasSpecularColor))
    tint *= texture(specularColorTexture, transformedUv(shadingUv, m.specularColorTransform, m.specularColor.w)).rgb;
  return tint;
}

// `dielectricWeight` scales the Fresnel term of the dielectric part (the specular map).
// The energy bookkeeping is the probe path's: the lobe gains the multiple-scattering
// share (reflectedShare's compensation) and diffuse keeps what the lobe does not reflect
// on average from v, so a light and the same light in the probe shade alike.
vec3 punctualPbr(Material m, vec3 n, vec3 v, vec3 diffuseColor, vec3 f0, float roughness, float metallic,
                 float dielectricWeight, vec2 ab) {
  const float alpha = max(roughness * roughness, 1e-3);
  const float nov = max(dot(n, v), 1e-4);
  const vec3 compensation =
      (kFeatures & kMultiScatter) == 0u ? vec3(1.0) : 1.0 + f0 * (1.0 / max(ab.x + ab.y, 1e-4) - 1.0);
  const float diffuseShare = 1.0 - maxComponent(reflectedShare(f0, ab) * mix(dielectricWeight, 1.0, metallic));
  vec3 sum = vec3(0.0);
  if ((kFeatures & kPunctualLights) == 0u) return sum;
  for (uint i = 0u; i < frame.options.z; ++i) {
    vec3 l;
    const vec3 incoming = lightIncoming(lights[i], worldPosition, l) * heightFieldShadow(m, l);
    const float nol = dot(n, l);
    if (nol <= 0.0) continue;
    // A disc light (a sun): specular from its point nearest the mirror direction, with the
    // lobe's peak lowered by the energy the disc spreads it over (lightDiscSpecular).
    vec3 ls = l;
    const float discNormalization = (kFeatures & kDiscLights) != 0u ? lightDiscSpecular(lights[i], n, v, alpha, ls) : 1.0;
    const float nols = max(dot(n, ls), 1e-4);
    const vec3 h = normalize(ls + v);
    const float voh = max(dot(v, h), 0.0);
    const vec3 f = (f0 + (1.0 - f0) * pow(1.0 - voh, 5.0)) * mix(dielectricWeight, 1.0, metallic);
    const vec3 specular = discNormalization * ggxDistribution(max(dot(n, h), 0.0), alpha) *
                          smithGgxCorrelatedVisibility(nov, nols, alpha) * f * compensation * nols;
    sum += (diffuseColor * diffuseShare / kPi * nol + specular) * incoming;
  }
  return sum;
}

vec3 classicShading(Material m, vec3 base, vec3 n, vec3 v, bool entering) {
  const vec4 k = m.classic0;  // ambient, diffuse, specular, shininess
  const float specular = specularWeight(m);
  const vec3 diffuseColor = base * lightMapFactor(m);
  vec3 result = k.x * diffuseColor * irradiance(n) / kPi;
  for (uint i = 0u; (kFeatures & kPunctualLights) != 0u && i < frame.options.z; ++i) {
    vec3 l;
    const vec3 incoming = lightIncoming(lights[i], worldPosition, l) * heightFieldShadow(m, l);
    const float nol = max(dot(n, l), 0.0);
    const float rov = max(dot(reflect(-l, n), v), 0.0);
    result += (k.y * diffuseColor * nol + k.z * specular * (nol > 0.0 ? pow(rov, k.w) : 0.0)) * incoming;
  }
  const vec3 mirror = prefiltered(reflect(-v, n), worldPosition, 0.0);
  float reflection = m.classic1.x, transmission = m.classic1.y;
  vec3 refracted = vec3(0.0);
  if (transmission > 0.0) {
    const float ior = m.transmission.y;
    const vec3 t = refract(-v, n, entering ? 1.0 / ior : ior);
    if (dot(t, t) == 0.0) {
      reflection += transmission;  // total internal reflection: the transmitted share reflects
      transmission = 0.0;
    } else {
      refracted = mix(prefiltered(t, worldPosition, 0.0), vec3(1.0), m.classic1.z);
    }
  }
  return result + reflection * mirror + transmission * refracted;
}

// The world length of one uv unit along T and B (parallax: depth in world units to uv).
vec2 uvWorldLength;

#ifdef PRISM_PARALLAX
float heightAt(Material m, vec2 uv) {
  return textureLod(heightTexture, transformedUv(uv, m.heightTransform, m.detail.w), 0.0).r;
}

// The height field hangs below the polygon: height 1 on it, height 0 at depth D =
// displacementScale (world units). Marching along -v from the polygon, depth d reaches uv
// texCoord - offset d with offset = (v.t / |dP/du|, v.b / |dP/dv|) / v.n; the hit is where
// d = (1 - h(uv)) D. Returns d.
float parallaxDepth(Material m, vec3 v, vec3 t, vec3 b, vec3 n) {
  const float depth = m.displacement.x, vn = max(dot(v, n), 0.05);
  const vec2 offset = vec2(dot(v, t), dot(v, b)) / uvWorldLength / vn;
  if (kNormalDetail == kParallaxOffset) {
    // One step, with offset limiting (no division by v.n): stays sane at grazing angles.
    return (1.0 - heightAt(m, texCoord)) * depth;
  }
  const float layers = mix(32.0, 8.0, vn), step = depth / layers;
  float d = 0.0, previous = 0.0;
  float gap = -(1.0 - heightAt(m, texCoord)) * depth, previousGap = gap;  // d - field depth
  for (int i = 0; i < 64 && gap < 0.0; ++i) {
    previous = d;
    previousGap = gap;
    d += step;
    gap = d - (1.0 - heightAt(m, texCoord - offset * d)) * depth;
  }
  if (kNormalDetail == kRelief) {  // binary search between the last two layers
    float lo = previous, hi = d;
    [[dont_unroll]] for (int i = 0; i < 8; ++i) {
      const float mid = 0.5 * (lo + hi);
      if (mid - (1.0 - heightAt(m, texCoord - offset * mid)) * depth < 0.0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return 0.5 * (lo + hi);
  }
  // Occlusion mapping: where the straight line between the last two samples crosses.
  return previous + (d - previous) * previousGap / min(previousGap - gap, -1e-12);
}

// The hit point (shadingUv at parallaxHitDepth) and the tangent frame it was found in.
float parallaxHitDepth = 0.0;
vec3 parallaxT, parallaxB, parallaxN;

// March from the hit toward the light, rising to the polygon: blocked where the field
// stands above the ray (past a small bias against self-intersection).
float heightFieldShadow(Material m, vec3 l) {
  if (m.volumeOffset.w < 0.5 || kNormalDetail == kParallaxOffset) return 1.0;
  const float ln = dot(l, parallaxN);
  if (ln <= 0.0) return 0.0;
  const float depth = m.displacement.x;
  const vec2 offset = vec2(dot(l, parallaxT), dot(l, parallaxB)) / uvWorldLength / ln;  // uv per unit of rise
  const int kSteps = 24;
  [[dont_unroll]] for (int i = 1; i < kSteps; ++i) {
    const float rise = parallaxHitDepth * float(i) / float(kSteps);
    const float fieldDepth = (1.0 - heightAt(m, shadingUv + offset * rise)) * depth;
    if (fieldDepth < parallaxHitDepth - rise - depth / 64.0) return 0.0;
  }
  return 1.0;
}
#else
float heightFieldShadow(Material m, vec3 l) { return 1.0; }
#endif

// The shading normal: the interpolated one (for vertex displacement the displaced
// facets'), tilted by the normal or height map (common/surface_normal.glsl).
vec3 shadingNormal(Material m) {
  const vec3 geometric = normalize(worldNormal);
  if (kNormalDetail == 0u) return geometric;
  if (kNormalDetail == 2u) {  // vertex displacement: the displaced mesh's facets
    const vec3 facet = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
    return dot(facet, geometric) < 0.0 ? -facet : facet;
  }
  // Bump: bumpScale height units per uv unit. Displacement moved the surface by scale x
  // height world units along N: divided by the world length of a uv unit along T and B
  // (the displacing stage's displacedSlope), the same tilt.
  vec2 slope = m.displacement.w > 0.5 ? displacedSlope : vec2(m.detail.y);
#ifdef PRISM_PARALLAX
  slope = m.displacement.x / uvWorldLength;
#endif
  return tiltedNormal(m, geometric, worldTangent, shadingUv, slope, normalTexture, heightTexture);
}

// Exactly 1, through a loop whose count the compiler cannot know. Why: lavapipe (Mesa 22.3)
// compiled a forward variant without any loop again at every frame it drew (perf: LLVM
// busy all through steady frames; the showcase's forward pass 340 ms instead of 20 with
// the shader cache off, BENCHMARKS.md), and a loop anywhere in the shader stops that. The
// punctual lights' loop was one until variants without lights compiled it out.
float keepsCompiledCode() {
  float lights = 0.0;
  for (uint i = 0u; i < frame.options.z; ++i) lights += 1.0;
  return 1.0 + 1e-30 * lights;  // 1 in float for any light count
}

// ForwardDebugView (passes/forward.hpp): what the pass shows instead of shading.
vec3 debugView(uint view, vec3 n, Material m) {
  if (view == 1u) return n * 0.5 + 0.5;
  if (view == 2u) return normalize(worldTangent.xyz) * 0.5 + 0.5;
  if (view == 3u) return vec3(fract(shadingUv), 0.0);
  if (view == 4u) {
    const float level = clamp(textureQueryLod(baseColorTexture, transformedUv(shadingUv, m.baseTransform, m.rotations.x)).y / 8.0, 0.0, 1.0);
    return vec3(level, 1.0 - abs(2.0 * level - 1.0), 1.0 - level);
  }
  return irradiance(n) / kPi;
}

void shadeFragment() {
  const Material m = material;
  const bool entering = (kFeatures & kDoubleSided) == 0u || gl_FrontFacing;
  shadingUv = texCoord;
#ifdef PRISM_PARALLAX
  uvWorldLength = worldLengthOfUv(worldPosition, texCoord);
  {
    const vec3 g = normalize(worldNormal), v0 = normalize(frame.eye.xyz - worldPosition);
    const vec3 t = normalize(worldTangent.xyz - g * dot(g, worldTangent.xyz));
    const vec3 b = worldTangent.w * cross(g, t);
    const float vn = max(dot(v0, g), 0.05);
    const float d = parallaxDepth(m, v0, t, b, g);
    parallaxHitDepth = d;
    parallaxT = t;
    parallaxB = b;
    parallaxN = g;
    shadingUv = texCoord - vec2(dot(v0, t), dot(v0, b)) / uvWorldLength / (kNormalDetail == kParallaxOffset ? 1.0 : vn) * d;
    const vec3 hit = worldPosition - v0 * (d / vn);
    const vec4 clip = frame.viewProjection * vec4(hit, 1.0);
    gl_FragDepth = kNormalDetail == kParallaxOffset ? gl_FragCoord.z : clip.z / clip.w;
  }
#endif
  vec3 n = shadingNormal(m);
  if (!entering) n = -n;
  const vec3 v = normalize(frame.eye.xyz - worldPosition);
  if (kDebugView != 0u) {
    color = vec4(debugView(kDebugView, n, m), 1.0);
    return;
  }

  vec3 base = m.baseColor.rgb * keepsCompiledCode();
  float alpha = m.baseColor.a;
  if (hasTexture(m, kHasBaseColor)) {
    const vec4 texel = texture(baseColorTexture, transformedUv(shadingUv, m.baseTransform, m.rotations.x));
    base *= texel.rgb;
    alpha *= texel.a;
  }
  if (kSurfaceTextures != 0u)
    base = patternedBase(m, base, objectPosition, volumeTexture, (kSurfaceTextures & kPatterns) != 0u,
                         (kSurfaceTextures & kVolumes) != 0u);
  float coverage = 1.0;  // what the colour's alpha carries
  if (kAlphaMask == 1u && alpha < m.alpha.x) discard;
  if (kAlphaMask == 2u) {  // a sharp but antialiased edge at the cutoff: coverage 0..1 over about a pixel
    coverage = clamp((alpha - m.alpha.x) / max(fwidth(alpha), 1e-4) + 0.5, 0.0, 1.0);
  }
  if (kAlphaMask == 3u) coverage = alpha;
  if (m.params.z > 0.5) {
    const ivec2 cell = ivec2(floor(worldPosition.xz * 2.0));
    base *= ((cell.x + cell.y) & 1) == 0 ? 1.0 : 0.3;
  }
  vec3 emissive = m.emissive.rgb;
  if (hasTexture(m, kHasEmissive))
    emissive *= texture(emissiveTexture, transformedUv(shadingUv, m.emissiveTransform, m.rotations.y)).rgb;
  if (kVariant == kClassic) {
    color = vec4(classicShading(m, base, n, v, entering) + emissive, coverage);
    return;
  }

  float metallic = m.params.x, roughness = m.params.y, occlusion = 1.0;
  if (hasTexture(m, kHasMetallicRoughness)) {
    const vec4 texel = texture(metallicRoughnessTexture, transformedUv(shadingUv, m.metalRoughTransform, m.rotations.z));
    metallic *= texel.b;
    roughness *= texel.g;
  }
  metallic = clamp(metallic, 0.0, 1.0);
  roughness = clamp(roughness, 0.0, 1.0);
  if (hasTexture(m, kHasOcclusion)) {
    const float texel = texture(occlusionTexture, transformedUv(shadingUv, m.occlusionTransform, m.rotations.w)).r;
    occlusion = 1.0 + m.emissive.w * (texel - 1.0);
  }

  const float ior = m.transmission.y;
  const float nov = max(dot(n, v), 1e-4);
  const vec2 ab = texture(brdfLut, vec2(nov, roughness)).rg;
  // KHR_materials_specular's colour tints the dielectric f0 (clamped to 1).
  const vec3 tint = specularTint(m);
  const vec3 dielectricF0 = min(vec3(((ior - 1.0) / (ior + 1.0)) * ((ior - 1.0) / (ior + 1.0))) * tint, vec3(1.0));
  const vec3 r = reflect(-v, n);
  const vec3 specularLight = prefiltered(r, worldPosition, roughness);
  const vec3 lightMap = lightMapFactor(m);
  const vec3 diffuseLight = base * lightMap * irradiance(n) / kPi;

  const vec3 metal = reflectedShare(base, ab) * specularLight;
  const float dielectricWeight = specularWeight(m);  // the specular map
  vec3 dielectric;
  const vec2 transmission = kVariant == kTransmissive ? transmissionAndThickness(m) : vec2(0.0);
  if (kVariant == kTransmissive && transmission.x > 0.0) {
    // Exact Fresnel for the smooth interface; what it does not reflect is refracted
    // (transmission) or diffused (the rest).
    const float fresnel = fresnelDielectric(nov, entering ? 1.0 / ior : ior) * dielectricWeight;
    const vec3 through = base * transmitted(m, v, n, entering, transmissionRoughness(roughness, ior), transmission.y,
                                            dielectricWeight);
    dielectric = fresnel * tint * specularLight + (1.0 - fresnel) * mix(diffuseLight, through, transmission.x);
  } else {
    // What the lobe does not reflect diffuses (with a coloured f0: less its largest channel,
    // as KHR_materials_specular's Fresnel mix has it).
    const vec3 share = reflectedShare(dielectricF0, ab) * dielectricWeight;
    dielectric = share * specularLight + (1.0 - maxComponent(share)) * diffuseLight;
  }
  vec3 lit = mix(dielectric, metal, metallic) * occlusion;
  lit += punctualPbr(m, n, v, base * lightMap * (1.0 - metallic), mix(dielectricF0, base, metallic), roughness, metallic,
                     dielectricWeight, ab);
  color = vec4(lit + emissive, coverage);
}

void main() {
  shadeFragment();
  if (kDebugView == 0u) color.rgb *= frame.exposure.x;  // debug views are for display as they are
  color.rgb = targetRadiance(color.rgb, kColorTarget);
}
