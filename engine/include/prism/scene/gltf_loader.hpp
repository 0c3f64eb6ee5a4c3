// glTF 2.0 (.gltf + .bin/images, or .glb) scenes through tinygltf: meshes (triangles),
// the node hierarchy, cameras, metal/rough materials with their textures and samplers,
// KHR_materials_emissive_strength, _ior, _transmission, _volume, _dispersion,
// KHR_texture_transform, KHR_lights_punctual and Prism's own PRISM_materials_displacement
// (gltf_loader.cpp has its schema). Every accessor is bounds-
// and type-checked; errors name the file and the element ("accessor 3 (POSITION of
// mesh 'Box' primitive 0): ...").
//
// File access is confined: every buffer and image uri resolves relative to the glTF's
// folder and must stay inside the allowed root (by default that folder): `..` escapes,
// absolute paths and symlinks that lead outside are refused, naming the uri and why.
// Only regular files are read (a FIFO or device would block), each up to maxFileBytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "prism/result.hpp"
#include "prism/scene/scene.hpp"

namespace prism::scene {

struct GltfLoadOptions {
  // Where uris may lead (an allow-list root, e.g. an asset library the glTF's textures
  // live in); unset: the glTF's own folder.
  std::optional<std::filesystem::path> allowedRoot;
  uint64_t maxFileBytes = uint64_t(2) << 30;  // per file: the glTF, each buffer, each image
};

Result<Scene> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace prism::scene
