#include "scene/gltf_screen.hpp"

#include <algorithm>
#include <cstring>

#include "image/screened_decode.hpp"

namespace prism::scene {

std::string jsonNestingProblem(std::string_view json) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (inString) {
      if (c == '\\')
        ++i;  // an escaped character, '"' included
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return "its JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels (at byte " +
               std::to_string(i) + ")";
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return {};
}

std::string_view glbJson(const std::vector<unsigned char>& bytes) {
  // Header: magic, version, length; then the first chunk: length, type "JSON", data.
  constexpr size_t kHeader = 12, kChunkHeader = 8;
  if (bytes.size() < kHeader + kChunkHeader) return {};
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + kHeader, sizeof length);
  const size_t available = bytes.size() - kHeader - kChunkHeader;
  return {reinterpret_cast<const char*>(bytes.data()) + kHeader + kChunkHeader,
          std::min<size_t>(length, available)};
}

std::string nodeForestProblem(const tinygltf::Model& model) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    for (const int child : model.nodes[n].children) {
      if (child < 0 || size_t(child) >= model.nodes.size())
        return "node " + std::to_string(n) + ": child " + std::to_string(child) + " does not exist";
      if (parent[child] != -1) {
        return "node " + std::to_string(child) + " is a child of node " + std::to_string(parent[child]) +
               " and of node " + std::to_string(n) + ": glTF's nodes must form trees";
      }
      parent[child] = int(n);
    }
  }
  for (size_t s = 0; s < model.scenes.size(); ++s) {
    std::vector<bool> listed(model.nodes.size(), false);
    for (const int root : model.scenes[s].nodes) {
      if (root < 0 || size_t(root) >= model.nodes.size()) continue;  // the loader names it
      const std::string where = "scene " + std::to_string(s) + ": node " + std::to_string(root);
      if (parent[root] != -1) return where + " is a root but a child of node " + std::to_string(parent[root]);
      if (listed[root]) return where + " is listed twice";
      listed[root] = true;
    }
  }
  return {};
}

bool decodeScreenedImage(tinygltf::Image* image, int index, std::string* error, std::string*, int width,
                         int height, const unsigned char* bytes, int size, void* userData) {
  auto pixels = image::decodePngOrJpeg({bytes, bytes + std::max(size, 0)}, static_cast<uint64_t*>(userData));
  if (pixels && ((width > 0 && pixels->width != width) || (height > 0 && pixels->height != height)))
    pixels = Error{"its size differs from the one asked for"};
  if (!pixels) {
    if (error)
      *error += "image " + std::to_string(index) + " '" + image->name + "': " + pixels.error().message;
    return false;
  }
  image->width = pixels->width;
  image->height = pixels->height;
  image->component = pixels->channels;
  image->bits = pixels->bits;
  image->pixel_type =
      pixels->bits == 16 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image = std::move(pixels->bytes);
  return true;
}

const std::vector<std::string>& supportedExtensions() {
  static const std::vector<std::string> extensions = {
      "KHR_lights_punctual",      "KHR_materials_dispersion",  "KHR_materials_emissive_strength",
      "KHR_materials_ior",        "KHR_materials_specular",    "KHR_materials_transmission",
      "KHR_materials_volume",     "KHR_texture_transform",     "PRISM_materials_displacement",
      "PRISM_materials_lightmap", "PRISM_materials_procedural"};
  return extensions;
}

std::string requiredExtensionsProblem(const tinygltf::Model& model) {
  const std::vector<std::string>& supported = supportedExtensions();
  for (const std::string& required : model.extensionsRequired) {
    if (std::find(supported.begin(), supported.end(), required) == supported.end())
      return "it requires the extension " + required + ", which Prism does not implement";
  }
  return {};
}

}  // namespace prism::scene
