// The glTF loader's working state, shared by its two halves: gltf_loader.cpp (accessors,
// images, meshes, lights, the node tree) and gltf_materials.cpp (textures, materials and
// their extensions). Internal: prism/scene/gltf_loader.hpp is the interface.
#pragma once

#include <tiny_gltf.h>

#include <glm/mat4x4.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "prism/result.hpp"
#include "prism/scene/scene.hpp"
#include "scene/confined_files.hpp"

namespace prism::scene::detail {

constexpr int kGlNearest = 9728, kGlLinear = 9729;
constexpr int kGlNearestMipmapNearest = 9984, kGlLinearMipmapNearest = 9985;
constexpr int kGlClampToEdge = 33071, kGlMirroredRepeat = 33648;

class GltfReader {
 public:
  // `files`: what read the uris, which knows why one was refused.
  GltfReader(const std::filesystem::path& path, const tinygltf::Model& model, const ConfinedFiles& files)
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

// "kind index 'name'", how errors name a glTF element.
std::string named(const std::string& kind, int index, const std::string& name);
// The extension `name` of `extensions`, or null.
const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const char* name);

}  // namespace prism::scene::detail
