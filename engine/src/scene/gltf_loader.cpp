#include "prism/scene/gltf_loader.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "image/image_limits.hpp"
#include "image/input_file.hpp"
#include "prism/scene/accessor_span.hpp"
#include "prism/scene/bounds.hpp"
#include "prism/try.hpp"
#include "scene/confined_files.hpp"
#include "scene/gltf_checks.hpp"
#include "scene/gltf_screen.hpp"
#include "scene/tangents.hpp"

namespace prism::scene {
namespace {

constexpr int kGlNearest = 9728, kGlLinear = 9729;
constexpr int kGlNearestMipmapNearest = 9984, kGlLinearMipmapNearest = 9985;
constexpr int kGlClampToEdge = 33071, kGlMirroredRepeat = 33648;

class Loader {
 public:
  // `files`: what read the uris, which knows why one was refused.
  Loader(const std::filesystem::path& path, const tinygltf::Model& model, const ConfinedFiles& files)
      : path_(path.string()), model_(model), files_(files) {}

  Result<Scene> load();

 private:
  Error fail(const std::string& element, const std::string& problem) const {
    return Error{path_ + ": " + element + ": " + problem};
  }

  // Reads accessor `index` as `components` floats per element (normalized integers allowed
  // when `allowNormalized`), checking type and bounds.
  Status readFloats(int index, int components, bool allowNormalized, const std::string& what,
                    std::vector<float>& out) const;
  Status readIndices(int index, const std::string& what, std::vector<uint32_t>& out) const;
  Result<const uint8_t*> elementData(const tinygltf::Accessor& accessor, size_t elementSize,
                                     const std::string& what) const;

  Status loadImages();
  Status loadTextures();
  Status loadMaterials();
  Status loadMeshes();
  Status readMaterialExtensions(const tinygltf::ExtensionMap& extensions, const std::string& what,
                                Material& material) const;
  Status addLight(int index, const glm::mat4& world, const std::string& node);
  Status readDisplacement(const tinygltf::Value& extension, const std::string& context,
                          Material& material) const;
  Status visit(int node, const glm::mat4& parent, int depth);
  Result<TextureRef> textureRef(const tinygltf::TextureInfo& info, const std::string& what, bool srgb);
  Result<TextureRef> textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                                const std::string& what, bool srgb, int uvSet = 0);
  // A texture-info object {"index": N, "texCoord": T, "extensions": {KHR_texture_transform}}
  // inside an extension.
  Result<TextureRef> extensionTexture(const tinygltf::Value& extension, const char* key,
                                      const std::string& what, int uvSet) const;
  Status readPrismExtensions(const tinygltf::ExtensionMap& extensions, const std::string& where,
                             Material& material) const;

  std::string path_;
  const tinygltf::Model& model_;
  const ConfinedFiles& files_;
  Scene scene_;
  std::vector<int> meshOf_;  // glTF mesh -> scene mesh
};

std::string named(const std::string& kind, int index, const std::string& name) {
  return kind + " " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

Result<const uint8_t*> Loader::elementData(const tinygltf::Accessor& accessor, size_t elementSize,
                                           const std::string& what) const {
  if (accessor.sparse.isSparse) return fail(what, "sparse accessors are not supported");
  if (accessor.bufferView < 0 || size_t(accessor.bufferView) >= model_.bufferViews.size()) {
    return fail(what, "buffer view " + std::to_string(accessor.bufferView) + " does not exist");
  }
  const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
  if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) {
    return fail(what, "buffer " + std::to_string(view.buffer) + " does not exist");
  }
  const tinygltf::Buffer& buffer = model_.buffers[view.buffer];
  if (!rangeFits(view.byteOffset, view.byteLength, buffer.data.size())) {
    return fail(what, "buffer view " + std::to_string(accessor.bufferView) + " (bytes " +
                          std::to_string(view.byteOffset) + "+" + std::to_string(view.byteLength) +
                          ") runs past buffer " + std::to_string(view.buffer) + " of " +
                          std::to_string(buffer.data.size()) + " bytes");
  }
  std::string problem;
  accessorSpan(accessor.byteOffset, accessor.count, view.byteStride, elementSize, view.byteLength, problem);
  if (!problem.empty()) return fail(what, problem + " (buffer view " + std::to_string(accessor.bufferView) + ")");
  return buffer.data.data() + view.byteOffset + accessor.byteOffset;
}

Status Loader::readFloats(int index, int components, bool allowNormalized, const std::string& what,
                          std::vector<float>& out) const {
  if (index < 0 || size_t(index) >= model_.accessors.size()) {
    return fail(what, "accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& accessor = model_.accessors[index];
  const std::string label = "accessor " + std::to_string(index) + " (" + what + ")";
  const int wantedType = components == 2   ? TINYGLTF_TYPE_VEC2
                         : components == 3 ? TINYGLTF_TYPE_VEC3
                                           : TINYGLTF_TYPE_VEC4;
  if (accessor.type != wantedType) return fail(label, "expected VEC" + std::to_string(components));
  size_t componentSize = 4;
  if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && allowNormalized &&
      accessor.normalized) {
    componentSize = 1;
  } else if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && allowNormalized &&
             accessor.normalized) {
    componentSize = 2;
  } else if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    return fail(label, "component type " + std::to_string(accessor.componentType) + " is not allowed (FLOAT" +
                           std::string(allowNormalized ? " or normalized UNSIGNED_BYTE/SHORT" : "") + ")");
  }
  const size_t elementSize = componentSize * components;
  PRISM_TRY_ASSIGN(const uint8_t* data, elementData(accessor, elementSize, label));
  const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
  const size_t stride = view.byteStride != 0 ? view.byteStride : elementSize;
  out.resize(accessor.count * components);
  for (size_t i = 0; i < accessor.count; ++i) {
    const uint8_t* element = data + i * stride;
    for (int c = 0; c < components; ++c) {
      float value;
      if (componentSize == 4) {
        std::memcpy(&value, element + 4 * c, 4);
      } else if (componentSize == 2) {
        uint16_t raw;
        std::memcpy(&raw, element + 2 * c, 2);
        value = raw / 65535.0f;
      } else {
        value = element[c] / 255.0f;
      }
      if (!std::isfinite(value))
        return fail(label, "element " + std::to_string(i) + " is NaN or infinite (vertex data must be finite)");
      out[i * components + c] = value;
    }
  }
  return {};
}

Status Loader::readIndices(int index, const std::string& what, std::vector<uint32_t>& out) const {
  if (index < 0 || size_t(index) >= model_.accessors.size()) {
    return fail(what, "accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& accessor = model_.accessors[index];
  const std::string label = "accessor " + std::to_string(index) + " (" + what + ")";
  if (accessor.type != TINYGLTF_TYPE_SCALAR) return fail(label, "indices must be SCALAR");
  size_t size = 0;
  switch (accessor.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      size = 1;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      size = 2;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      size = 4;
      break;
    default:
      return fail(label, "component type " + std::to_string(accessor.componentType) +
                             " is not an index type (UNSIGNED_BYTE/SHORT/INT)");
  }
  PRISM_TRY_ASSIGN(const uint8_t* data, elementData(accessor, size, label));
  const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
  const size_t stride = view.byteStride != 0 ? view.byteStride : size;
  out.resize(accessor.count);
  for (size_t i = 0; i < accessor.count; ++i) {
    uint32_t value = 0;
    std::memcpy(&value, data + i * stride, size);
    out[i] = value;
  }
  return {};
}

Status Loader::loadImages() {
  for (size_t i = 0; i < model_.images.size(); ++i) {
    const tinygltf::Image& image = model_.images[i];
    const std::string what = named("image", int(i), image.name.empty() ? image.uri : image.name);
    if (image.width <= 0 || image.height <= 0 || image.image.empty()) {
      if (const std::string why = image.uri.empty() ? "" : files_.refusal(image.uri); !why.empty())
        return fail(what, "uri '" + image.uri + "' not read: " + why);
      return fail(what, "could not be decoded");
    }
    if (image.component < 1 || image.component > 4 || (image.bits != 8 && image.bits != 16)) {
      return fail(what, "unsupported pixel layout");
    }
    const size_t pixels = size_t(image.width) * image.height;
    const size_t bytesPerComponent = image.bits / 8;
    if (image.image.size() < pixels * image.component * bytesPerComponent)
      return fail(what, "pixel data truncated");
    ImageRgba32f out = ImageRgba32f::filled(uint32_t(image.width), uint32_t(image.height), 0, 0, 0, 1);
    const float scale = image.bits == 8 ? 1.0f / 255.0f : 1.0f / 65535.0f;
    for (size_t p = 0; p < pixels; ++p) {
      for (int c = 0; c < image.component; ++c) {
        const size_t at = (p * image.component + c) * bytesPerComponent;
        uint32_t raw = image.image[at];
        if (bytesPerComponent == 2) raw |= uint32_t(image.image[at + 1]) << 8;
        out.pixels[p * 4 + c] = float(raw) * scale;
      }
      if (image.component == 1) out.pixels[p * 4 + 1] = out.pixels[p * 4 + 2] = out.pixels[p * 4];
    }
    scene_.images.push_back(std::move(out));
  }
  return {};
}

Status Loader::loadTextures() {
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

const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const char* name) {
  const auto it = extensions.find(name);
  return it != extensions.end() && it->second.IsObject() ? &it->second : nullptr;
}

Result<TextureRef> Loader::textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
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

Result<TextureRef> Loader::textureRef(const tinygltf::TextureInfo& info, const std::string& what, bool srgb) {
  return textureRef(info.index, info.texCoord, info.extensions, what, srgb);
}

Status Loader::loadMaterials() {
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
Status Loader::readMaterialExtensions(const tinygltf::ExtensionMap& extensions, const std::string& what,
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
    PRISM_TRY_ASSIGN(material.transmissionTexture, extensionTexture(*transmission, "transmissionTexture", context, 0));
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

Result<TextureRef> Loader::extensionTexture(const tinygltf::Value& extension, const char* key,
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
Status Loader::readPrismExtensions(const tinygltf::ExtensionMap& extensions, const std::string& where,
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
Status Loader::readDisplacement(const tinygltf::Value& extension, const std::string& context,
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
Status Loader::addLight(int index, const glm::mat4& world, const std::string& node) {
  if (index < 0 || size_t(index) >= model_.lights.size())
    return fail(node, "KHR_lights_punctual light " + std::to_string(index) + " does not exist");
  const tinygltf::Light& source = model_.lights[index];
  const std::string what = named("light", index, source.name);
  Light light;
  light.name = source.name;
  if (source.type == "directional") {
    light.type = LightType::Directional;
  } else if (source.type == "point") {
    light.type = LightType::Point;
  } else if (source.type == "spot") {
    light.type = LightType::Spot;
  } else {
    return fail(what, "type '" + source.type + "': expected directional, point or spot");
  }
  if (!source.color.empty()) {
    if (source.color.size() != 3) return fail(what, "color must be 3 numbers");
    for (int c = 0; c < 3; ++c) light.color[c] = float(source.color[c]);
  }
  light.intensity = float(source.intensity);
  light.range = float(source.range);
  light.innerConeAngle = float(source.spot.innerConeAngle);
  light.outerConeAngle = float(source.spot.outerConeAngle);
  if (!(light.intensity >= 0.0f && light.intensity <= kMaxEmission))
    return fail(what, "intensity must be from 0 to " + std::to_string(kMaxEmission));
  if (!std::isfinite(light.range) || light.range < 0.0f) return fail(what, "range must be >= 0");
  if (!glm::all(glm::greaterThanEqual(light.color, glm::vec3(0.0f))) ||
      !std::isfinite(light.color.r + light.color.g + light.color.b))
    return fail(what, "color components must be >= 0");
  if (light.type == LightType::Spot &&
      !(light.innerConeAngle >= 0.0f && light.innerConeAngle < light.outerConeAngle &&
        light.outerConeAngle <= 1.5707964f)) {
    return fail(what, "spot cone angles must satisfy 0 <= inner < outer <= pi/2");
  }
  if (const std::string problem = orientingTransformProblem(world); !problem.empty())
    return fail(node, "KHR_lights_punctual: " + problem);
  light.position = glm::vec3(world[3]);
  light.direction = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f));
  scene_.lights.push_back(light);
  return {};
}

Status Loader::loadMeshes() {
  const auto defaultMaterial = uint32_t(scene_.materials.size() - 1);
  for (size_t m = 0; m < model_.meshes.size(); ++m) {
    const tinygltf::Mesh& source = model_.meshes[m];
    Mesh mesh;
    mesh.name = source.name;
    if (source.primitives.empty()) return fail(named("mesh", int(m), source.name), "has no primitives");
    for (size_t p = 0; p < source.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = source.primitives[p];
      const std::string where = "mesh " + std::to_string(m) +
                                (source.name.empty() ? "" : " '" + source.name + "'") + " primitive " +
                                std::to_string(p);
      if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES) {
        return fail(where, "mode " + std::to_string(primitive.mode) + " is not supported (triangles only)");
      }
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) return fail(where, "has no POSITION");
      std::vector<float> positions, normals, uvs, uvs1;
      PRISM_TRY(readFloats(position->second, 3, false, "POSITION of " + where, positions));
      const size_t count = positions.size() / 3;
      if (const auto it = primitive.attributes.find("NORMAL"); it != primitive.attributes.end()) {
        PRISM_TRY(readFloats(it->second, 3, false, "NORMAL of " + where, normals));
      }
      if (const auto it = primitive.attributes.find("TEXCOORD_0"); it != primitive.attributes.end()) {
        PRISM_TRY(readFloats(it->second, 2, true, "TEXCOORD_0 of " + where, uvs));
      }
      if (const auto it = primitive.attributes.find("TEXCOORD_1"); it != primitive.attributes.end()) {
        PRISM_TRY(readFloats(it->second, 2, true, "TEXCOORD_1 of " + where, uvs1));
      }
      std::vector<float> tangents;
      if (const auto it = primitive.attributes.find("TANGENT"); it != primitive.attributes.end()) {
        PRISM_TRY(readFloats(it->second, 4, false, "TANGENT of " + where, tangents));
      }
      if ((!normals.empty() && normals.size() != positions.size()) ||
          (!uvs.empty() && uvs.size() / 2 != count) || (!uvs1.empty() && uvs1.size() / 2 != count) ||
          (!tangents.empty() && tangents.size() / 4 != count)) {
        return fail(where, "attributes have different element counts");
      }
      std::vector<uint32_t> indices;
      if (primitive.indices >= 0) {
        PRISM_TRY(readIndices(primitive.indices, "indices of " + where, indices));
      } else {
        for (uint32_t i = 0; i < count; ++i) indices.push_back(i);
      }
      if (indices.size() % 3 != 0)
        return fail(where, std::to_string(indices.size()) + " indices are not whole triangles");
      for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= count) {
          return fail("accessor " + std::to_string(primitive.indices) + " (indices of " + where + ")",
                      "index " + std::to_string(indices[i]) + " at " + std::to_string(i) +
                          " is out of range (" + std::to_string(count) + " vertices)");
        }
      }
      if (primitive.material >= int(model_.materials.size())) {
        return fail(where, "material " + std::to_string(primitive.material) + " does not exist");
      }
      const auto base = uint32_t(scene_.vertices.size());
      for (size_t v = 0; v < count; ++v) {
        Vertex vertex{};
        vertex.position = glm::make_vec3(&positions[3 * v]);
        vertex.normal = normals.empty() ? glm::vec3(0, 0, 1) : glm::make_vec3(&normals[3 * v]);
        vertex.uv = uvs.empty() ? glm::vec2(0) : glm::make_vec2(&uvs[2 * v]);
        vertex.uv1 = uvs1.empty() ? vertex.uv : glm::make_vec2(&uvs1[2 * v]);
        if (!tangents.empty()) {
          vertex.tangent = glm::make_vec4(&tangents[4 * v]);
          vertex.tangent.w = vertex.tangent.w < 0.0f ? -1.0f : 1.0f;
        }
        scene_.vertices.push_back(vertex);
      }
      if (tangents.empty()) {  // glTF: MikkTSpace tangents from positions, normals and uvs
        generateTangents(std::span(scene_.vertices).subspan(base), indices);
      }
      mesh.primitives.push_back({uint32_t(scene_.indices.size()), uint32_t(indices.size()),
                                 primitive.material >= 0 ? uint32_t(primitive.material) : defaultMaterial});
      for (uint32_t index : indices) scene_.indices.push_back(base + index);
    }
    meshOf_.push_back(int(scene_.meshes.size()));
    scene_.meshes.push_back(std::move(mesh));
  }
  return {};
}

Status Loader::visit(int index, const glm::mat4& parent, int depth) {
  if (index < 0 || size_t(index) >= model_.nodes.size())
    return fail("node " + std::to_string(index), "does not exist");
  if (depth > 256) return fail("node " + std::to_string(index), "hierarchy deeper than 256 (a cycle?)");
  const tinygltf::Node& node = model_.nodes[index];
  glm::mat4 local(1.0f);
  if (node.matrix.size() == 16) {
    for (int i = 0; i < 16; ++i) glm::value_ptr(local)[i] = float(node.matrix[i]);
  } else {
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (node.translation.size() == 3) {
      t = glm::translate(t, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {
      r = glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                   float(node.rotation[2])));
    }
    if (node.scale.size() == 3) s = glm::scale(s, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    local = t * r * s;
  }
  const glm::mat4 world = parent * local;
  if (node.mesh >= 0) {
    if (size_t(node.mesh) >= model_.meshes.size()) {
      return fail(named("node", index, node.name), "mesh " + std::to_string(node.mesh) + " does not exist");
    }
    if (scene_.instances.size() == kMaxInstances)
      return fail("scene", "more than " + std::to_string(kMaxInstances) + " mesh instances");
    scene_.instances.push_back({uint32_t(meshOf_[node.mesh]), world});
  }
  if (node.camera >= 0) {
    if (size_t(node.camera) >= model_.cameras.size()) {
      return fail(named("node", index, node.name),
                  "camera " + std::to_string(node.camera) + " does not exist");
    }
    const tinygltf::Camera& camera = model_.cameras[node.camera];
    if (camera.type == "perspective") {
      const auto& p = camera.perspective;
      const std::string what = named("camera", node.camera, camera.name);
      if (!(p.yfov > 0.0 && p.yfov < 3.14159265358979))
        return fail(what, "yfov " + std::to_string(p.yfov) + " is not in (0, pi)");
      if (!(p.znear > 0.0) || !std::isfinite(p.znear))
        return fail(what, "znear " + std::to_string(p.znear) + " must be above 0");
      if (p.zfar != 0.0 && !(p.zfar > p.znear))
        return fail(what, "zfar " + std::to_string(p.zfar) + " must be beyond znear " + std::to_string(p.znear));
      if (p.aspectRatio < 0.0 || !std::isfinite(p.aspectRatio))
        return fail(what, "aspectRatio " + std::to_string(p.aspectRatio) + " must be above 0");
      if (const std::string problem = orientingTransformProblem(world); !problem.empty())
        return fail(named("node", index, node.name), "camera: " + problem);
      Camera out;
      out.name = camera.name;
      out.world = world;
      out.yfov = float(camera.perspective.yfov);
      out.aspect = float(camera.perspective.aspectRatio);
      out.znear = float(camera.perspective.znear);
      // No zfar: glTF's infinite projection.
      out.zfar = camera.perspective.zfar > 0 ? float(camera.perspective.zfar) : std::numeric_limits<float>::infinity();
      scene_.cameras.push_back(out);
    }
  }
  if (const tinygltf::Value* punctual = findExtension(node.extensions, "KHR_lights_punctual")) {
    if (!punctual->Has("light") || !punctual->Get("light").IsInt())
      return fail(named("node", index, node.name), "KHR_lights_punctual needs a light index");
    PRISM_TRY(addLight(punctual->Get("light").GetNumberAsInt(), world, named("node", index, node.name)));
  }
  for (int child : node.children) PRISM_TRY(visit(child, world, depth + 1));
  return {};
}

Result<Scene> Loader::load() {
  PRISM_TRY(loadImages());
  PRISM_TRY(loadTextures());
  PRISM_TRY(loadMaterials());
  PRISM_TRY(loadMeshes());
  const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
  if (!model_.scenes.empty()) {
    if (size_t(sceneIndex) >= model_.scenes.size())
      return fail("scene " + std::to_string(sceneIndex), "does not exist");
    for (int node : model_.scenes[sceneIndex].nodes) PRISM_TRY(visit(node, glm::mat4(1.0f), 0));
  }
  if (scene_.instances.empty()) return fail("scene", "has no mesh instances");
  if (const std::string problem = sceneExtentProblem(scene_); !problem.empty()) return fail("scene", problem);
  scene_.probe = worldBounds(scene_).centre();  // the probe: the centre of the scene's bounds
  return std::move(scene_);
}

}  // namespace

Result<Scene> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
  if (const std::string problem = image::inputFileProblem(path); !problem.empty())
    return Error{path.string() + ": " + problem};
  const std::filesystem::path folder = std::filesystem::absolute(path).lexically_normal().parent_path();
  // The glTF itself: a regular file within the size limit (wherever a link to it leads).
  std::vector<unsigned char> bytes;
  std::string why;
  if (!readRegularFile(path, options.maxFileBytes, bytes, why))
    return Error{path.string() + ": " + why};
  if (options.allowedRoot && options.allowedRoot->empty())
    return Error{path.string() + ": the allowed root (--asset-root) is an empty path"};
  const bool binary = path.extension() == ".glb";
  const std::string_view json =
      binary ? glbJson(bytes) : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (const std::string problem = jsonNestingProblem(json); !problem.empty())
    return Error{path.string() + ": " + problem};
  ConfinedFiles uris(options.allowedRoot.value_or(folder), folder, options.maxFileBytes);
  tinygltf::TinyGLTF gltf;
  gltf.SetFsCallbacks(uris.callbacks());
  uint64_t pixelBudget = image::kMaxImagePixels;  // for all the file's images together
  gltf.SetImageLoader(decodeScreenedImage, &pixelBudget);
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                     unsigned(bytes.size()), folder.string())
                         : gltf.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                                    unsigned(bytes.size()), folder.string());
  if (!ok) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return Error{path.string() + ": " + (error.empty() ? std::string("not a readable glTF file") : error)};
  }
  for (const std::string& problem : {requiredExtensionsProblem(model), nodeForestProblem(model)})
    if (!problem.empty()) return Error{path.string() + ": " + problem};
  return Loader(path, model, uris).load();
}

}  // namespace prism::scene
