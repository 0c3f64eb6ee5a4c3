// glTF files for tests that go through the loader as a user's file does: a UV sphere
// with exact normals, uvs (u around, v pole to pole) and one material, written as
// NAME.gltf beside its NAME.bin.
#pragma once

#include <filesystem>
#include <string>

namespace prism::test {

struct GltfSphere {
  float radius = 1.0f;
  unsigned segments = 256;  // around the equator
  unsigned rings = 128;     // pole to pole
  // The glTF material object, written as given: e.g. a pbrMetallicRoughness block and
  // "extensions": {"KHR_materials_ior": {"ior": 1.5}}.
  std::string materialJson = R"({"pbrMetallicRoughness": {"metallicFactor": 1, "roughnessFactor": 0}})";
  // More top-level members, written as given: e.g. "images": [...], "textures": [...].
  std::string moreJson;
};

// Writes `path` (.gltf) and its buffer beside it; false when either cannot be written.
bool writeSphereGltf(const std::filesystem::path& path, const GltfSphere& sphere);

}  // namespace prism::test
