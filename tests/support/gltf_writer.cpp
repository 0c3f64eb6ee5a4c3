#include "gltf_writer.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <regex>
#include <vector>

namespace prism::test {

bool writeSphereGltf(const std::filesystem::path& path, const GltfSphere& sphere) {
  std::vector<float> positions, normals, uvs;
  std::vector<uint32_t> indices;
  const double pi = 3.14159265358979323846;
  for (unsigned ring = 0; ring <= sphere.rings; ++ring) {
    const double theta = pi * ring / sphere.rings;  // from +Y
    for (unsigned segment = 0; segment <= sphere.segments; ++segment) {
      const double phi = 2.0 * pi * segment / sphere.segments;
      const double n[3] = {std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
      for (int c = 0; c < 3; ++c) {
        normals.push_back(float(n[c]));
        positions.push_back(float(sphere.radius * n[c]));
      }
      uvs.insert(uvs.end(), {float(segment) / sphere.segments, float(ring) / sphere.rings});
    }
  }
  const unsigned row = sphere.segments + 1;
  for (unsigned ring = 0; ring < sphere.rings; ++ring) {
    for (unsigned segment = 0; segment < sphere.segments; ++segment) {
      const uint32_t a = ring * row + segment, b = a + row;  // b is below a
      indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});  // counter-clockwise seen from outside
    }
  }
  const size_t vertexBytes = positions.size() * sizeof(float), indexBytes = indices.size() * sizeof(uint32_t);
  const size_t uvBytes = uvs.size() * sizeof(float);
  std::filesystem::path bin = path;
  bin.replace_extension(".bin");
  {
    std::ofstream out(bin, std::ios::binary);
    out.write(reinterpret_cast<const char*>(positions.data()), std::streamsize(vertexBytes));
    out.write(reinterpret_cast<const char*>(normals.data()), std::streamsize(vertexBytes));
    out.write(reinterpret_cast<const char*>(indices.data()), std::streamsize(indexBytes));
    out.write(reinterpret_cast<const char*>(uvs.data()), std::streamsize(uvBytes));
    if (!out) return false;
  }
  const float r = sphere.radius;
  const size_t vertices = positions.size() / 3;
  std::ofstream gltf(path);
  gltf << R"({"asset": {"version": "2.0"},
  "extensionsUsed": [)";
  // Declare every KHR extension the material names.
  const std::regex extension(R"re("(KHR_[a-z_]+)")re");
  bool first = true;
  for (auto it = std::sregex_iterator(sphere.materialJson.begin(), sphere.materialJson.end(), extension);
       it != std::sregex_iterator(); ++it) {
    gltf << (first ? "" : ", ") << '"' << (*it)[1] << '"';
    first = false;
  }
  gltf << R"(],
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 3}, "indices": 2, "material": 0}]}],
  "materials": [)" << sphere.materialJson << R"(],
  "buffers": [{"uri": ")" << bin.filename().string() << R"(", "byteLength": )" << 2 * vertexBytes + indexBytes + uvBytes << R"(}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": )" << vertexBytes << R"(},
    {"buffer": 0, "byteOffset": )" << vertexBytes << R"(, "byteLength": )" << vertexBytes << R"(},
    {"buffer": 0, "byteOffset": )" << 2 * vertexBytes << R"(, "byteLength": )" << indexBytes << R"(},
    {"buffer": 0, "byteOffset": )" << 2 * vertexBytes + indexBytes << R"(, "byteLength": )" << uvBytes << R"(}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": )" << vertices << R"(, "type": "VEC3",
     "min": [)" << -r << ", " << -r << ", " << -r << R"(], "max": [)" << r << ", " << r << ", " << r << R"(]},
    {"bufferView": 1, "componentType": 5126, "count": )" << vertices << R"(, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5125, "count": )" << indices.size() << R"(, "type": "SCALAR"},
    {"bufferView": 3, "componentType": 5126, "count": )" << vertices << R"(, "type": "VEC2"}])"
       << (sphere.moreJson.empty() ? "" : ",\n  " + sphere.moreJson) << "}\n";
  return bool(gltf);
}

}  // namespace prism::test
