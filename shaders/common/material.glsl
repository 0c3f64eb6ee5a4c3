// The materials as the forward and capture passes read them: prism/passes/scene_view.hpp
// GpuMaterial, member by member (tests/unit/material_layout_test.cpp reads the SPIR-V).
#ifndef PRISM_MATERIAL_GLSL
#define PRISM_MATERIAL_GLSL

struct Material {
  vec4 baseColor;
  vec4 emissive;           // rgb already x emissive strength, w occlusion strength
  vec4 params;             // metallic, roughness, checker (0/1), shading model (0 metal/rough, 1 classic)
  vec4 baseTransform;      // KHR_texture_transform: offset.xy, scale.xy
  vec4 emissiveTransform;
  vec4 metalRoughTransform;
  vec4 occlusionTransform;
  vec4 rotations;          // base colour, emissive, metal/rough, occlusion
  vec4 transmission;       // transmission, ior, thickness (0 thin-walled), dispersion
  vec4 attenuation;        // rgb colour, w distance (0: none)
  vec4 classic0;           // ambient, diffuse, specular, shininess
  vec4 classic1;           // reflection, transmission, white mix, which textures are bound (kHas* bits)
  vec4 normalTransform;
  vec4 heightTransform;
  vec4 detail;             // normal scale, bump scale, normal rotation, height rotation
  vec4 displacement;       // scale, bias, target edge pixels, mode (0 none, 1 tessellation, 2 vertex)
  vec4 alpha;              // alpha cutoff, specular factor, specular map rotation, alpha mode (0 opaque, 1 mask, 2 blend)
  vec4 specularTransform;
  vec4 proceduralA;        // procedural colour A, w scale
  vec4 proceduralB;        // procedural colour B, w octaves
  vec4 volumeScale;        // volume texture: object position x scale + offset; w procedural pattern (scene::Pattern)
  vec4 volumeOffset;       // w: parallax self-shadowing (0/1)
  vec4 lightMapTransform;
  vec4 lightMap;           // factor rgb, w light map rotation
  vec4 specularColor;      // KHR_materials_specular colour factor (rgb), w its texture's rotation
  vec4 specularColorTransform;
  vec4 transmissionTransform;
  vec4 thicknessTransform;
  vec4 transmissionMaps;   // transmission and thickness map rotations
};

// Bits of classic1.w: a material samples only the textures it has.
const uint kHasBaseColor = 1u, kHasMetallicRoughness = 2u, kHasOcclusion = 4u, kHasEmissive = 8u;
const uint kHasNormal = 16u, kHasHeight = 32u, kHasSpecular = 64u, kHasLightMap = 128u, kHasVolume = 256u;
const uint kHasSpecularColor = 512u, kHasTransmission = 1024u, kHasThickness = 2048u;

#ifdef PRISM_TEXTURE_VARIANT
// The forward pipelines name the textures their materials may have (kTextures, a
// specialization constant declared before this file): the others compile out.
bool hasTexture(Material m, uint bit) { return (kTextures & bit) != 0u && (uint(m.classic1.w) & bit) != 0u; }
#else
bool hasTexture(Material m, uint bit) { return (uint(m.classic1.w) & bit) != 0u; }
#endif

vec2 transformedUv(vec2 uv, vec4 offsetScale, float rotation) {
  const float c = cos(rotation), s = sin(rotation);
  return mat2(c, -s, s, c) * (uv * offsetScale.zw) + offsetScale.xy;
}

#ifdef PRISM_SURFACE_PATTERNS
#include "procedural.glsl"

// The base colour times the material's procedural pattern and volume texture, both at
// the object-space position. `patterns` and `volumes` false leave those out (the
// forward pass passes specialization constants: lavapipe pays for untaken branches).
vec3 patternedBase(Material m, vec3 base, vec3 objectPosition, sampler3D volume, bool patterns, bool volumes) {
  const uint pattern = uint(m.volumeScale.w);
  if (patterns && pattern != 0u) {
    const float t = patternValue(pattern, objectPosition * m.proceduralA.w, uint(m.proceduralB.w));
    base *= mix(m.proceduralA.rgb, m.proceduralB.rgb, t);
  }
  if (volumes && hasTexture(m, kHasVolume)) base *= texture(volume, objectPosition * m.volumeScale.xyz + m.volumeOffset.xyz).rgb;
  return base;
}
#endif

#endif
