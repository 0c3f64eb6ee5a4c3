#include "prism/scene/gltf_loader.hpp"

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
#include "scene/gltf_reader.hpp"
#include "scene/gltf_screen.hpp"
#include "scene/tangents.hpp"

namespace prism::scene {
namespace detail {

std::string named(const std::string& kind, int index, const std::string& name) {
  return kind + " " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const char* name) {
  const auto it = extensions.find(name);
  return it != extensions.end() && it->second.IsObject() ? &it->second : nullptr;
}

Result<const uint8_t*> GltfReader::elementData(const tinygltf::Accessor& accessor, size_t elementSize,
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
  if (!problem.empty())
    return fail(what, problem + " (buffer view " + std::to_string(accessor.bufferView) + ")");
  return buffer.data.data() + view.byteOffset + accessor.byteOffset;
}

Status GltfReader::readFloats(int index, int components, bool allowNormalized, const std::string& what,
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

Status GltfReader::readIndices(int index, const std::string& what, std::vector<uint32_t>& out) const {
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

Status GltfReader::loadImages() {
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

Status GltfReader::addLight(int index, const glm::mat4& world, const std::string& node) {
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

Status GltfReader::loadMeshes() {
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

Status GltfReader::visit(int index, const glm::mat4& parent, int depth) {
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
      out.zfar = camera.perspective.zfar > 0 ? float(camera.perspective.zfar)
                                             : std::numeric_limits<float>::infinity();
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

Result<Scene> GltfReader::load() {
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

}  // namespace detail

using detail::GltfReader;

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
  return GltfReader(path, model, uris).load();
}

}  // namespace prism::scene
