// glTF 2.0 (.gltf + .bin/images, or .glb) scenes through tinygltf: meshes (triangles),
// the node hierarchy, cameras, metal/rough materials with their textures and samplers,
// KHR_materials_emissive_strength, _ior, _transmission, _volume, _dispersion,
// KHR_texture_transform, KHR_lights_punctual and Prism's own PRISM_materials_displacement
// (gltf_loader.cpp has its schema). Every accessor is bounds-
// and type-checked; errors name the file and the element ("accessor 3 (POSITION of
// mesh 'Box' primitive 0): ...").
#pragma once

#include <filesystem>

#include "prism/result.hpp"
#include "prism/scene/scene.hpp"

namespace prism::scene {

Result<Scene> loadGltf(const std::filesystem::path& path);

}  // namespace prism::scene
