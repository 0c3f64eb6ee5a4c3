// glTF textures, samplers and materials, with the extensions Prism reads (the loader's
// second half: gltf_reader.hpp).
#include <tiny_gltf.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "prism/try.hpp"
#include "scene/gltf_checks.hpp"
#include "scene/gltf_reader.hpp"

namespace prism::scene::detail {
namespace {

// A number member of an extension object, `fallback` when absent; an error when it is not
// a finite number within [low, high].
Result<float> extensionNumber(const tinygltf::Value& object, const char* key, float fallback, float low,
                              float high, const std::string& what) {
  if (!object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  const double value = v.IsNumber() ? v.GetNumberAsDouble() : std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(value) || value < low || value > high) {
    return Error{what + ": " + key + " must be a number from " + std::to_string(low) + " to " +
                 std::to_string(high)};
  }
  return float(value);
}

// Three numbers, each within [low, high]; `fallback` when absent.
Result<glm::vec3> extensionVec3(const tinygltf::Value& object, const char* key, glm::vec3 fallback, float low,
                                float high, const std::string& what) {
  if (!object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  const std::string problem =
      std::string(key) + " must be 3 numbers from " + std::to_string(low) + " to " + std::to_string(high);
  if (!v.IsArray() || v.ArrayLen() != 3) return Error{what + ": " + problem};
  glm::vec3 result;
  for (int c = 0; c < 3; ++c) {
    const double value = v.Get(c).IsNumber() ? v.Get(c).GetNumberAsDouble() : std::nan("");
    if (!(value >= low && value <= high)) return Error{what + ": " + problem};
    result[c] = float(value);
  }
  return result;
}

const std::string kTransformTexCoord = "KHR_texture_transform texCoord must stay ";

// KHR_texture_transform's offset, scale and rotation into `ref`; false when it names a uv
// set other than `uvSet`.
bool applyTextureTransform(const tinygltf::Value& transform, int uvSet, TextureRef& ref) {
  auto vec2 = [&](const char* key, glm::vec2 fallback) {
    if (!transform.Has(key)) return fallback;
    const tinygltf::Value& v = transform.Get(key);
    if (!v.IsArray() || v.ArrayLen() != 2) return fallback;
    return glm::vec2(float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble()));
  };
  ref.offset = vec2("offset", ref.offset);
  ref.scale = vec2("scale", ref.scale);
  if (transform.Has("rotation")) ref.rotation = float(transform.Get("rotation").GetNumberAsDouble());
  return !transform.Has("texCoord") || transform.Get("texCoord").GetNumberAsInt() == uvSet;
}

}  // namespace

Status GltfReader::loadTextures() {
  for (size_t i = 0; i < model_.textures.size(); ++i) {
    const tinygltf::Texture& texture = model_.textures[i];
    const std::string what = named("texture", int(i), texture.name);
    if (texture.source < 0 || size_t(texture.source) >= model_.images.size()) {
      return fail(what, "image " + std::to_string(texture.source) + " does not exist");
    }
    Texture out;
    out.image = uint32_t(texture.source);
    if (texture.sampler >= 0) {
      if (size_t(texture.sampler) >= model_.samplers.size()) {
        return fail(what, "sampler " + std::to_string(texture.sampler) + " does not exist");
      }
      const tinygltf::Sampler& sampler = model_.samplers[texture.sampler];
      out.magFilter = sampler.magFilter == kGlNearest ? Filter::Nearest : Filter::Linear;
      out.minFilter = (sampler.minFilter == kGlNearest || sampler.minFilter == kGlNearestMipmapNearest ||
                       sampler.minFilter == 9986)
                          ? Filter::Nearest
                          : Filter::Linear;
      out.mipFilter =
          (sampler.minFilter == kGlNearestMipmapNearest || sampler.minFilter == kGlLinearMipmapNearest)
              ? Filter::Nearest
              : Filter::Linear;
      auto wrap = [](int mode) {
        return mode == kGlClampToEdge      ? Wrap::ClampToEdge
               : mode == kGlMirroredRepeat ? Wrap::MirroredRepeat
                                           : Wrap::Repeat;
      };
      out.wrapU = wrap(sampler.wrapS);
      out.wrapV = wrap(sampler.wrapT);
      (void)kGlLinear;
    }
    scene_.textures.push_back(out);
  }
  return {};
}

Result<TextureRef> GltfReader::textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                                          const std::string& what, bool srgb, int uvSet) {
  TextureRef ref;
  if (index < 0) return ref;
  if (size_t(index) >= scene_.textures.size())
    return fail(what, "texture " + std::to_string(index) + " does not exist");
  if (texCoord != uvSet) {
    return fail(what, "texCoord " + std::to_string(texCoord) + ": this texture reads TEXCOORD_" +
                          std::to_string(uvSet) + " (TEXCOORD_1 is for light maps only)");
  }
  ref.texture = index;
  if (srgb) scene_.textures[index].srgb = true;
  if (const auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
    if (!applyTextureTransform(it->second, uvSet, ref))
      return fail(what, kTransformTexCoord + std::to_string(uvSet));
  }
  return ref;
}

Result<TextureRef> GltfReader::textureRef(const tinygltf::TextureInfo& info, const std::string& what,
                                          bool srgb) {
  return textureRef(info.index, info.texCoord, info.extensions, what, srgb);
}

Status GltfReader::loadMaterials() {
  for (size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& source = model_.materials[i];
    const std::string what = named("material", int(i), source.name);
    Material material;
    material.name = source.name;
    const auto& pbr = source.pbrMetallicRoughness;
    for (int c = 0; c < 4; ++c) material.baseColor[c] = float(pbr.baseColorFactor[c]);
    material.metallic = float(pbr.metallicFactor);
    material.roughness = float(pbr.roughnessFactor);
    float emissiveStrength = 1.0f;
    if (const auto it = source.extensions.find("KHR_materials_emissive_strength");
        it != source.extensions.end() && it->second.Has("emissiveStrength")) {
      emissiveStrength = float(it->second.Get("emissiveStrength").GetNumberAsDouble());
    }
    for (int c = 0; c < 3; ++c) material.emissive[c] = float(source.emissiveFactor[c]) * emissiveStrength;
    if (const std::string problem = materialFactorsProblem(material, emissiveStrength); !problem.empty())
      return fail(what, problem);
    PRISM_TRY_ASSIGN(material.baseColorTexture,
                     textureRef(pbr.baseColorTexture, what + " base colour", true));
    PRISM_TRY_ASSIGN(material.metallicRoughnessTexture,
                     textureRef(pbr.metallicRoughnessTexture, what + " metallic-roughness", false));
    PRISM_TRY_ASSIGN(material.emissiveTexture, textureRef(source.emissiveTexture, what + " emissive", true));
    PRISM_TRY_ASSIGN(material.normalTexture,
                     textureRef(source.normalTexture.index, source.normalTexture.texCoord,
                                source.normalTexture.extensions, what + " normal", false));
    material.normalScale = float(source.normalTexture.scale);
    PRISM_TRY_ASSIGN(material.occlusionTexture,
                     textureRef(source.occlusionTexture.index, source.occlusionTexture.texCoord,
                                source.occlusionTexture.extensions, what + " occlusion", false));
    material.occlusionStrength = float(source.occlusionTexture.strength);
    material.doubleSided = source.doubleSided;
    if (source.alphaMode == "MASK") {
      material.alphaMode = AlphaMode::Mask;
      material.alphaCutoff = float(source.alphaCutoff);
    } else if (source.alphaMode == "BLEND") {
      material.alphaMode = AlphaMode::Blend;
    } else if (source.alphaMode != "OPAQUE" && !source.alphaMode.empty()) {
      return fail(what, "alphaMode '" + source.alphaMode + "': expected OPAQUE, MASK or BLEND");
    }
    PRISM_TRY(readMaterialExtensions(source.extensions, what, material));
    if (material.specularColorTexture.texture >= 0)
      scene_.textures[material.specularColorTexture.texture].srgb = true;  // colour, as glTF stores it
    scene_.materials.push_back(material);
  }
  // Primitives without a material get glTF's default (white, metallic 1, roughness 1).
  Material fallback;
  fallback.name = "gltf.default";
  scene_.materials.push_back(fallback);
  return {};
}

// KHR_materials_ior, _transmission (and its texture), _volume (thickness texture too; its
// thickness is taken in world units) and _dispersion.
Status GltfReader::readMaterialExtensions(const tinygltf::ExtensionMap& extensions, const std::string& what,
                                          Material& material) const {
  const std::string where = path_ + ": " + what;
  constexpr float kHuge = 1e30f;
  if (const tinygltf::Value* ior = findExtension(extensions, "KHR_materials_ior")) {
    PRISM_TRY_ASSIGN(material.ior,
                     extensionNumber(*ior, "ior", 1.5f, 1.0f, 10.0f, where + " KHR_materials_ior"));
  }
  if (const tinygltf::Value* transmission = findExtension(extensions, "KHR_materials_transmission")) {
    const std::string context = where + " KHR_materials_transmission";
    PRISM_TRY_ASSIGN(material.transmission,
                     extensionNumber(*transmission, "transmissionFactor", 0.0f, 0.0f, 1.0f, context));
    PRISM_TRY_ASSIGN(material.transmissionTexture,
                     extensionTexture(*transmission, "transmissionTexture", context, 0));
  }
  if (const tinygltf::Value* volume = findExtension(extensions, "KHR_materials_volume")) {
    const std::string context = where + " KHR_materials_volume";
    PRISM_TRY_ASSIGN(material.thickness,
                     extensionNumber(*volume, "thicknessFactor", 0.0f, 0.0f, kHuge, context));
    PRISM_TRY_ASSIGN(material.thicknessTexture, extensionTexture(*volume, "thicknessTexture", context, 0));
    PRISM_TRY_ASSIGN(const float distance,
                     extensionNumber(*volume, "attenuationDistance", 0.0f, 0.0f, kHuge, context));
    material.attenuationDistance = distance;  // absent: +infinity, stored as 0 (no absorption)
    PRISM_TRY_ASSIGN(material.attenuationColor,
                     extensionVec3(*volume, "attenuationColor", glm::vec3(1.0f), 0.0f, 1.0f, context));
  }
  if (const tinygltf::Value* specular = findExtension(extensions, "KHR_materials_specular")) {
    const std::string context = where + " KHR_materials_specular";
    PRISM_TRY_ASSIGN(material.specularFactor,
                     extensionNumber(*specular, "specularFactor", 1.0f, 0.0f, 1.0f, context));
    PRISM_TRY_ASSIGN(material.specularTexture, extensionTexture(*specular, "specularTexture", context, 0));
    PRISM_TRY_ASSIGN(material.specularColor,
                     extensionVec3(*specular, "specularColorFactor", glm::vec3(1.0f), 0.0f, 1e6f, context));
    PRISM_TRY_ASSIGN(material.specularColorTexture,
                     extensionTexture(*specular, "specularColorTexture", context, 0));
  }
  PRISM_TRY(readPrismExtensions(extensions, where, material));
  if (const tinygltf::Value* dispersion = findExtension(extensions, "KHR_materials_dispersion")) {
    PRISM_TRY_ASSIGN(material.dispersion, extensionNumber(*dispersion, "dispersion", 0.0f, 0.0f, 100.0f,
                                                          where + " KHR_materials_dispersion"));
  }
  return {};
}

Result<TextureRef> GltfReader::extensionTexture(const tinygltf::Value& extension, const char* key,
                                                const std::string& what, int uvSet) const {
  if (!extension.Has(key)) return TextureRef{};
  const tinygltf::Value& info = extension.Get(key);
  if (!info.IsObject() || !info.Has("index") || !info.Get("index").IsInt())
    return Error{what + ": " + key + " must be a texture reference {\"index\": N}"};
  const int index = info.Get("index").GetNumberAsInt();
  const int texCoord = info.Has("texCoord") ? info.Get("texCoord").GetNumberAsInt() : uvSet;
  if (index < 0 || size_t(index) >= scene_.textures.size())
    return Error{what + ": " + key + " " + std::to_string(index) + " does not exist"};
  if (texCoord != uvSet)
    return Error{what + ": " + key + " texCoord " + std::to_string(texCoord) + ": expected " +
                 std::to_string(uvSet)};
  TextureRef ref;
  ref.texture = index;
  if (info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform") &&
      !applyTextureTransform(info.Get("extensions").Get("KHR_texture_transform"), uvSet, ref))
    return Error{what + ": " + key + " " + kTransformTexCoord + std::to_string(uvSet)};
  return ref;
}

// Prism's own material extensions (nothing ratified covers these):
//   PRISM_materials_displacement (below);
//   PRISM_materials_lightmap: {"lightMapTexture": {"index": N, "texCoord": 1}, "factor": [r, g, b]}
//     baked light on TEXCOORD_1 multiplying diffuse lighting;
//   PRISM_materials_procedural: {"pattern": "checker" | "valueNoise" | "gradientNoise" | "fbm" |
//     "marble" | "wood", "colorA": [r, g, b], "colorB": [r, g, b], "scale": 4, "octaves": 5}
//     at the object-space position, multiplying the base colour.
Status GltfReader::readPrismExtensions(const tinygltf::ExtensionMap& extensions, const std::string& where,
                                       Material& material) const {
  if (const tinygltf::Value* detail = findExtension(extensions, "PRISM_materials_displacement")) {
    PRISM_TRY(readDisplacement(*detail, where + " PRISM_materials_displacement", material));
  }
  if (const tinygltf::Value* lightMap = findExtension(extensions, "PRISM_materials_lightmap")) {
    const std::string context = where + " PRISM_materials_lightmap";
    PRISM_TRY_ASSIGN(material.lightMapTexture, extensionTexture(*lightMap, "lightMapTexture", context, 1));
    if (material.lightMapTexture.texture < 0) return Error{context + ": lightMapTexture is required"};
    PRISM_TRY_ASSIGN(material.lightMapFactor,
                     extensionVec3(*lightMap, "factor", glm::vec3(1.0f), 0.0f, 1e6f, context));
  }
  if (const tinygltf::Value* procedural = findExtension(extensions, "PRISM_materials_procedural")) {
    const std::string context = where + " PRISM_materials_procedural";
    const std::string pattern = procedural->Has("pattern") && procedural->Get("pattern").IsString()
                                    ? procedural->Get("pattern").Get<std::string>()
                                    : "";
    const char* names[] = {"checker", "valueNoise", "gradientNoise", "fbm", "marble", "wood"};
    for (uint32_t i = 0; i < 6; ++i) {
      if (pattern == names[i]) material.procedural.pattern = Pattern(i + 1);
    }
    if (material.procedural.pattern == Pattern::None) {
      return Error{context + ": pattern '" + pattern +
                   "': expected checker, valueNoise, gradientNoise, fbm, marble or wood"};
    }
    ProceduralTexture& p = material.procedural;
    PRISM_TRY_ASSIGN(p.colorA, extensionVec3(*procedural, "colorA", p.colorA, 0.0f, 1e6f, context));
    PRISM_TRY_ASSIGN(p.colorB, extensionVec3(*procedural, "colorB", p.colorB, 0.0f, 1e6f, context));
    PRISM_TRY_ASSIGN(p.scale, extensionNumber(*procedural, "scale", p.scale, 1e-6f, 1e6f, context));
    PRISM_TRY_ASSIGN(const float octaves,
                     extensionNumber(*procedural, "octaves", 5.0f, 1.0f, 12.0f, context));
    p.octaves = uint32_t(octaves);
  }
  return {};
}

// PRISM_materials_displacement (Prism's own; no displacement extension is ratified):
//   {"heightTexture": {"index": N}, "scale": 0.05, "bias": 0, "edgePixels": 8,
//    "technique": "bump" | "tessellation" | "vertex" | "parallax" | "parallaxOcclusion" | "relief",
//    "selfShadowing": false}
// The height is the texture's red channel. scale and bias are world units (bump: height
// units per uv unit); the default technique is tessellation.
Status GltfReader::readDisplacement(const tinygltf::Value& extension, const std::string& context,
                                    Material& material) const {
  if (!extension.Has("heightTexture"))
    return Error{context + ": heightTexture must be a texture reference {\"index\": N}"};
  PRISM_TRY_ASSIGN(material.heightTexture, extensionTexture(extension, "heightTexture", context, 0));
  PRISM_TRY_ASSIGN(const float scale, extensionNumber(extension, "scale", 0.05f, -1e6f, 1e6f, context));
  PRISM_TRY_ASSIGN(material.displacementBias, extensionNumber(extension, "bias", 0.0f, -1e6f, 1e6f, context));
  PRISM_TRY_ASSIGN(material.displacementEdgePixels,
                   extensionNumber(extension, "edgePixels", 8.0f, 1.0f, 1024.0f, context));
  const std::string technique = extension.Has("technique") && extension.Get("technique").IsString()
                                    ? extension.Get("technique").Get<std::string>()
                                    : "tessellation";
  material.displacementScale = scale;
  if (extension.Has("selfShadowing")) {
    if (!extension.Get("selfShadowing").IsBool())
      return Error{context + ": selfShadowing must be true or false"};
    material.parallaxShadows = extension.Get("selfShadowing").Get<bool>();
  }
  if (technique == "bump") {
    material.bumpScale = scale;
  } else if (technique == "tessellation") {
    material.displacement = Displacement::Tessellation;
  } else if (technique == "vertex") {
    material.displacement = Displacement::Vertex;
  } else if (technique == "parallax") {
    material.parallax = Parallax::Offset;
  } else if (technique == "parallaxOcclusion") {
    material.parallax = Parallax::Occlusion;
  } else if (technique == "relief") {
    material.parallax = Parallax::Relief;
  } else {
    return Error{context + ": technique '" + technique +
                 "': expected bump, tessellation, vertex, parallax, parallaxOcclusion or relief"};
  }
  return {};
}

// KHR_lights_punctual: the light shines down the node's local -Z from its origin.

}  // namespace prism::scene::detail
