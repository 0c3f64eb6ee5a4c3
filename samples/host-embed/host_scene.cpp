#include "host_scene.hpp"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "prism/image.hpp"
#include "prism/passes/material.hpp"
#include "prism/scene/accessor_span.hpp"

namespace {

constexpr int kGlNearest = 9728, kGlNearestMipmapNearest = 9984, kGlLinearMipmapNearest = 9985;
constexpr int kGlNearestMipmapLinear = 9986, kGlClampToEdge = 33071, kGlMirroredRepeat = 33648;

// Copies and transitions run once, before the first frame: the host waits for them.
class OneTimeCommands {
 public:
  explicit OneTimeCommands(const HostDevice& device) : device_(device) {
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = device.commandPool;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    check(vkAllocateCommandBuffers(device.device, &allocate, &commands_), "vkAllocateCommandBuffers");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer");
  }
  VkCommandBuffer commands() const { return commands_; }
  void submitAndWait() {
    check(vkEndCommandBuffer(commands_), "vkEndCommandBuffer");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands_;
    check(vkQueueSubmit(device_.queue, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit");
    check(vkQueueWaitIdle(device_.queue), "vkQueueWaitIdle");
    vkFreeCommandBuffers(device_.device, device_.commandPool, 1, &commands_);
  }

 private:
  const HostDevice& device_;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
};

glm::mat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[i]);
    return m;
  }
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3)
    m[3] =
        glm::vec4(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]), 1.0f);
  if (node.rotation.size() == 4) {
    const glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                      float(node.rotation[2]));
    m = m * glm::mat4_cast(q);
  }
  if (node.scale.size() == 3) {
    m = m * glm::mat4(glm::vec4(float(node.scale[0]), 0, 0, 0), glm::vec4(0, float(node.scale[1]), 0, 0),
                      glm::vec4(0, 0, float(node.scale[2]), 0), glm::vec4(0, 0, 0, 1));
  }
  return m;
}

// Where accessor `index`'s elements lie, each `elementBytes` wide and `stride` apart;
// null, with `problem` saying why, when the accessor does not fit its buffer.
const unsigned char* accessorData(const tinygltf::Model& model, int index, size_t elementBytes,
                                  size_t& stride, std::string& problem) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    problem = "accessor " + std::to_string(index) + " does not exist";
    return nullptr;
  }
  const tinygltf::Accessor& accessor = model.accessors[index];
  if (accessor.bufferView < 0 || size_t(accessor.bufferView) >= model.bufferViews.size()) {
    problem = "accessor " + std::to_string(index) + " has no buffer view";
    return nullptr;
  }
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size() ||
      !prism::scene::rangeFits(view.byteOffset, view.byteLength, model.buffers[view.buffer].data.size())) {
    problem = "accessor " + std::to_string(index) + ": its buffer view runs past its buffer";
    return nullptr;
  }
  std::string why;
  stride = prism::scene::accessorSpan(accessor.byteOffset, accessor.count, view.byteStride, elementBytes,
                                      view.byteLength, why)
               .stride;
  if (!why.empty()) {
    problem = "accessor " + std::to_string(index) + ": " + why;
    return nullptr;
  }
  return model.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset;
}

// A float accessor's elements, `components` floats each (empty, with `problem`, if bad).
std::vector<float> readFloats(const tinygltf::Model& model, int index, int components, std::string& problem) {
  size_t stride = 0;
  const unsigned char* data = accessorData(model, index, components * sizeof(float), stride, problem);
  if (data == nullptr) return {};
  if (model.accessors[index].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    problem = "accessor " + std::to_string(index) + " is not float";
    return {};
  }
  const size_t count = model.accessors[index].count;
  std::vector<float> out(count * components);
  for (size_t i = 0; i < count; ++i) std::memcpy(&out[i * components], data + i * stride, components * 4);
  return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int index, std::string& problem) {
  const int type =
      index >= 0 && size_t(index) < model.accessors.size() ? model.accessors[index].componentType : 0;
  const size_t bytes = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                       : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                       : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                        : 0;
  if (bytes == 0) {
    problem = "indices: accessor " + std::to_string(index) + " is missing or not unsigned";
    return {};
  }
  size_t stride = 0;
  const unsigned char* data = accessorData(model, index, bytes, stride, problem);
  if (data == nullptr) return {};
  std::vector<uint32_t> out(model.accessors[index].count, 0);
  for (size_t i = 0; i < out.size(); ++i) std::memcpy(&out[i], data + i * stride, bytes);  // little endian
  return out;
}

float extensionNumber(const tinygltf::ExtensionMap& extensions, const char* extension, const char* key,
                      float fallback) {
  const auto it = extensions.find(extension);
  if (it == extensions.end() || !it->second.Has(key)) return fallback;
  return float(it->second.Get(key).GetNumberAsDouble());
}

prism::Material hostMaterial(const tinygltf::Material& source) {
  prism::Material m;
  m.name = source.name;
  const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
  for (int c = 0; c < 4; ++c) m.baseColor[c] = float(pbr.baseColorFactor[c]);
  m.metallic = float(pbr.metallicFactor);
  m.roughness = float(pbr.roughnessFactor);
  m.baseColorTexture.texture = pbr.baseColorTexture.index;
  for (int c = 0; c < 3; ++c) m.emissive[c] = float(source.emissiveFactor[c]);
  m.emissive *=
      extensionNumber(source.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0f);
  m.doubleSided = source.doubleSided;
  m.transmission =
      extensionNumber(source.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0f);
  m.ior = extensionNumber(source.extensions, "KHR_materials_ior", "ior", 1.5f);
  m.thickness = extensionNumber(source.extensions, "KHR_materials_volume", "thicknessFactor", 0.0f);
  m.attenuationDistance =
      extensionNumber(source.extensions, "KHR_materials_volume", "attenuationDistance", 0.0f);
  if (const auto it = source.extensions.find("KHR_materials_volume");
      it != source.extensions.end() && it->second.Has("attenuationColor")) {
    for (int c = 0; c < 3; ++c)
      m.attenuationColor[c] = float(it->second.Get("attenuationColor").Get(c).GetNumberAsDouble());
  }
  return m;
}

}  // namespace

HostBuffer createBuffer(const HostDevice& device, VkDeviceSize size, VkBufferUsageFlags usage,
                        bool hostVisible) {
  HostBuffer buffer;
  buffer.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  check(vkCreateBuffer(device.device, &info, nullptr, &buffer.buffer), "vkCreateBuffer");
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device.device, buffer.buffer, &requirements);
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex =
      device.memoryType(requirements.memoryTypeBits, hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                       VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                                                 : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  check(vkAllocateMemory(device.device, &allocate, nullptr, &buffer.memory), "vkAllocateMemory");
  check(vkBindBufferMemory(device.device, buffer.buffer, buffer.memory, 0), "vkBindBufferMemory");
  if (hostVisible)
    check(vkMapMemory(device.device, buffer.memory, 0, size, 0, &buffer.mapped), "vkMapMemory");
  return buffer;
}

void destroyBuffer(const HostDevice& device, HostBuffer& buffer) {
  vkDestroyBuffer(device.device, buffer.buffer, nullptr);
  vkFreeMemory(device.device, buffer.memory, nullptr);
  buffer = {};
}

HostImage createImage(const HostDevice& device, VkImageType type, VkFormat format, VkExtent3D extent,
                      VkImageUsageFlags usage, VkImageViewType viewType, VkImageAspectFlags aspect) {
  HostImage image;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = type;
  info.format = format;
  info.extent = extent;
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  check(vkCreateImage(device.device, &info, nullptr, &image.image), "vkCreateImage");
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device.device, image.image, &requirements);
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex =
      device.memoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  check(vkAllocateMemory(device.device, &allocate, nullptr, &image.memory), "vkAllocateMemory");
  check(vkBindImageMemory(device.device, image.image, image.memory, 0), "vkBindImageMemory");
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image.image;
  viewInfo.viewType = viewType;
  viewInfo.format = format;
  viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
  check(vkCreateImageView(device.device, &viewInfo, nullptr, &image.view), "vkCreateImageView");
  return image;
}

void destroyImage(const HostDevice& device, HostImage& image) {
  vkDestroyImageView(device.device, image.view, nullptr);
  vkDestroyImage(device.device, image.image, nullptr);
  vkFreeMemory(device.device, image.memory, nullptr);
  image = {};
}

std::string HostScene::load(const HostDevice& device, const std::filesystem::path& gltf) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  const bool binary = gltf.extension() == ".glb";
  const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, gltf.string())
                             : loader.LoadASCIIFromFile(&model, &error, &warning, gltf.string());
  if (!loaded) return gltf.string() + ": " + error;

  // Nodes depth first from the scene's roots, as Prism's own loader orders them.
  std::vector<prism::Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<prism::Light> lights;
  bool haveCamera = false;
  std::string problem;  // the first thing found wrong
  auto visit = [&](auto&& self, int index, const glm::mat4& parent) -> void {
    if (!problem.empty()) return;
    if (index < 0 || size_t(index) >= model.nodes.size()) {
      problem = "node " + std::to_string(index) + " does not exist";
      return;
    }
    const tinygltf::Node& node = model.nodes[index];
    const glm::mat4 world = parent * localMatrix(node);
    if (node.mesh >= int(model.meshes.size()))
      problem = "mesh " + std::to_string(node.mesh) + " does not exist";
    if (node.mesh >= 0 && problem.empty()) {
      for (const tinygltf::Primitive& primitive : model.meshes[node.mesh].primitives) {
        const auto positionIt = primitive.attributes.find("POSITION");
        const auto normalIt = primitive.attributes.find("NORMAL");
        const auto uvIt = primitive.attributes.find("TEXCOORD_0");
        const std::vector<float> positions = positionIt != primitive.attributes.end()
                                                 ? readFloats(model, positionIt->second, 3, problem)
                                                 : std::vector<float>{};
        const std::vector<float> normals = normalIt != primitive.attributes.end()
                                               ? readFloats(model, normalIt->second, 3, problem)
                                               : std::vector<float>{};
        const std::vector<float> uvs = uvIt != primitive.attributes.end()
                                           ? readFloats(model, uvIt->second, 2, problem)
                                           : std::vector<float>{};
        const std::vector<uint32_t> primitiveIndices = readIndices(model, primitive.indices, problem);
        const size_t count = positions.size() / 3;
        if (problem.empty() && (count == 0 || (!normals.empty() && normals.size() != positions.size()) ||
                                (!uvs.empty() && uvs.size() / 2 != count)))
          problem = "a primitive's POSITION, NORMAL and TEXCOORD_0 disagree in count (or it has none)";
        if (problem.empty() &&
            (primitive.material < 0 || size_t(primitive.material) >= model.materials.size()))
          problem = "a primitive has no material (host-embed keeps no default one)";
        for (uint32_t i : primitiveIndices) {
          if (problem.empty() && i >= count)
            problem = "index " + std::to_string(i) + " past its primitive's vertices";
        }
        if (!problem.empty()) return;
        const auto base = uint32_t(vertices.size());
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (size_t v = 0; v < positions.size() / 3; ++v) {
          prism::Vertex vertex{};
          vertex.position = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
          if (!normals.empty()) vertex.normal = {normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]};
          if (!uvs.empty()) vertex.uv = {uvs[2 * v], uvs[2 * v + 1]};
          vertex.uv1 = vertex.uv;
          lo = glm::min(lo, vertex.position);
          hi = glm::max(hi, vertex.position);
          vertices.push_back(vertex);
        }
        const auto first = uint32_t(indices.size());
        for (uint32_t i : primitiveIndices) indices.push_back(base + i);
        const glm::vec3 centre(world * glm::vec4(0.5f * (lo + hi), 1.0f));
        draws_.push_back(
            {world, centre, first, uint32_t(indices.size()) - first, uint32_t(primitive.material)});
      }
    }
    if (node.camera >= int(model.cameras.size()))
      problem = "camera " + std::to_string(node.camera) + " does not exist";
    if (node.camera >= 0 && !haveCamera && problem.empty()) {
      const tinygltf::PerspectiveCamera& p = model.cameras[node.camera].perspective;
      cameraWorld_ = world;
      cameraYfov_ = float(p.yfov);
      cameraNear_ = float(p.znear);
      cameraFar_ = p.zfar > 0.0 ? float(p.zfar) : 100.0f;
      cameraAspect_ = float(p.aspectRatio);
      haveCamera = true;
    }
    if (const auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end()) {
      const int index = it->second.Get("light").GetNumberAsInt();
      if (index < 0 || size_t(index) >= model.lights.size()) {
        problem = "light " + std::to_string(index) + " does not exist";
        return;
      }
      const tinygltf::Light& source = model.lights[index];
      prism::Light light;
      light.type = source.type == "directional" ? prism::LightType::Directional
                   : source.type == "spot"      ? prism::LightType::Spot
                                                : prism::LightType::Point;
      if (source.color.size() == 3) light.color = {source.color[0], source.color[1], source.color[2]};
      light.intensity = float(source.intensity);
      light.range = float(source.range);
      light.innerConeAngle = float(source.spot.innerConeAngle);
      light.outerConeAngle = float(source.spot.outerConeAngle);
      light.position = glm::vec3(world[3]);
      light.direction = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f));
      lights.push_back(light);
    }
    for (int child : node.children) self(self, child, world);
  };
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (size_t(sceneIndex) >= model.scenes.size()) return gltf.string() + ": no scene";
  for (int root : model.scenes[sceneIndex].nodes) visit(visit, root, glm::mat4(1.0f));
  for (const tinygltf::Texture& texture : model.textures) {
    if (texture.source < 0 || size_t(texture.source) >= model.images.size() ||
        texture.sampler >= int(model.samplers.size()))
      problem = "a texture's image or sampler does not exist";
  }
  for (const tinygltf::Material& material : model.materials) {
    for (int t : {material.pbrMetallicRoughness.baseColorTexture.index, material.emissiveTexture.index}) {
      if (t >= int(model.textures.size()))
        problem = "material '" + material.name + "': texture " + std::to_string(t) + " does not exist";
    }
  }
  if (!problem.empty()) return gltf.string() + ": " + problem;

  // Images in RGBA16F (Prism's scenes do the same): sRGB ones (base colour, emissive)
  // decoded to linear first. Missing textures need none: Prism fills empty slots.
  std::vector<bool> srgb(model.images.size(), false);
  for (const tinygltf::Material& material : model.materials) {
    for (int t : {material.pbrMetallicRoughness.baseColorTexture.index, material.emissiveTexture.index}) {
      if (t >= 0) srgb[model.textures[t].source] = true;
    }
  }
  std::vector<std::vector<float>> pixels;
  std::vector<VkExtent2D> extents;
  for (size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& image = model.images[i];
    if (image.bits != 8 || image.component < 1)
      return gltf.string() + ": image " + std::to_string(i) + " is not 8-bit";
    std::vector<float> rgba(size_t(image.width) * image.height * 4, 1.0f);
    for (size_t p = 0; p < size_t(image.width) * image.height; ++p) {
      for (int c = 0; c < 4; ++c) {
        const int from = image.component == 1 ? 0 : c;
        if (c >= image.component && !(image.component == 1 && c < 3)) continue;
        const float value = float(image.image[p * image.component + from]) / 255.0f;
        rgba[p * 4 + c] = srgb[i] && c < 3 ? prism::srgbToLinear(value) : value;
      }
    }
    pixels.push_back(std::move(rgba));
    extents.push_back({uint32_t(image.width), uint32_t(image.height)});
  }
  // Samplers: one per glTF texture.
  auto wrap = [](int mode) {
    return mode == kGlClampToEdge      ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
           : mode == kGlMirroredRepeat ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                                       : VK_SAMPLER_ADDRESS_MODE_REPEAT;
  };
  std::vector<uint32_t> textureImage;
  for (size_t t = 0; t < model.textures.size(); ++t) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    textureImage.push_back(uint32_t(model.textures[t].source));
    if (model.textures[t].sampler >= 0) {
      const tinygltf::Sampler& s = model.samplers[model.textures[t].sampler];
      info.magFilter = s.magFilter == kGlNearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
      const bool nearestMin = s.minFilter == kGlNearest || s.minFilter == kGlNearestMipmapNearest ||
                              s.minFilter == kGlNearestMipmapLinear;
      info.minFilter = nearestMin ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
      info.mipmapMode = s.minFilter == kGlNearestMipmapNearest || s.minFilter == kGlLinearMipmapNearest
                            ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                            : VK_SAMPLER_MIPMAP_MODE_LINEAR;
      info.addressModeU = wrap(s.wrapS);
      info.addressModeV = wrap(s.wrapT);
    }
    VkSampler sampler = VK_NULL_HANDLE;
    check(vkCreateSampler(device.device, &info, nullptr, &sampler), "vkCreateSampler");
    samplers_.push_back(sampler);
  }

  if (std::string problem = upload(device, pixels, extents); !problem.empty()) return problem;

  // Materials, packed in Prism's layout at the device's uniform offset alignment.
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device.physicalDevice, &properties);
  const VkDeviceSize alignment = properties.limits.minUniformBufferOffsetAlignment;
  const VkDeviceSize stride = (sizeof(prism::GpuMaterial) + alignment - 1) / alignment * alignment;
  const size_t materialCount = std::max<size_t>(1, model.materials.size());
  materials_ = createBuffer(device, materialCount * stride, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const prism::Material material = hostMaterial(model.materials[i]);
    const prism::GpuMaterial packed = prism::packMaterial(material);
    std::memcpy(static_cast<std::byte*>(materials_.mapped) + i * stride, &packed, sizeof(packed));
    info_.push_back(prism::materialInfo(material));
    prism::MaterialTextures bound{};  // slots left empty take Prism's defaults
    if (const int base = material.baseColorTexture.texture; base >= 0) {
      bound.baseColor = images_[textureImage[base]].view;
      bound.baseColorSampler = samplers_[base];
    }
    textures_.push_back(bound);
  }

  std::vector<prism::GpuDrawTransform> transforms;
  for (const prism::Draw& draw : draws_) transforms.push_back(prism::drawTransform(draw.world));
  std::vector<prism::GpuLight> packedLights;
  for (const prism::Light& light : lights) packedLights.push_back(prism::packLight(light));
  if (packedLights.empty()) packedLights.push_back({});  // the buffer holds at least one
  auto hostBuffer = [&](const auto& items, VkBufferUsageFlags usage) {
    const VkDeviceSize bytes = items.size() * sizeof(items[0]);
    HostBuffer buffer = createBuffer(device, bytes, usage, true);
    std::memcpy(buffer.mapped, items.data(), bytes);
    return buffer;
  };
  vertices_ = hostBuffer(vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = hostBuffer(indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  transforms_ = hostBuffer(transforms, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  lights_ = hostBuffer(packedLights, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  view_.vertices = {vertices_.buffer, vertices_.size};
  view_.indices = {indices_.buffer, indices_.size};
  view_.materials = {materials_.buffer, materials_.size};
  view_.materialStride = stride;
  view_.drawTransforms = {transforms_.buffer, transforms_.size};
  view_.lights = {lights_.buffer, lights_.size};
  // Written by the host before the first frame and waited for: nothing pending.
  view_.bufferState = {};
  view_.lightCount = uint32_t(lights.size());
  view_.draws = draws_;
  view_.materialTextures = textures_;
  view_.materialInfo = info_;
  view_.images = sceneImages_;
  return {};
}

std::string HostScene::upload(const HostDevice& device, const std::vector<std::vector<float>>& rgba,
                              const std::vector<VkExtent2D>& extents) {
  std::vector<HostBuffer> staging;
  OneTimeCommands once(device);
  auto uploadImage = [&](const std::vector<float>& texels, VkImageType type, VkExtent3D extent,
                         VkImageViewType viewType) {
    HostImage image = createImage(device, type, VK_FORMAT_R16G16B16A16_SFLOAT, extent,
                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, viewType,
                                  VK_IMAGE_ASPECT_COLOR_BIT);
    std::vector<uint16_t> halves(texels.size());
    for (size_t i = 0; i < texels.size(); ++i) halves[i] = glm::packHalf1x16(texels[i]);
    HostBuffer& source =
        staging.emplace_back(createBuffer(device, halves.size() * 2, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true));
    std::memcpy(source.mapped, halves.data(), halves.size() * 2);
    imageBarrier(once.commands(), image.image, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = extent;
    vkCmdCopyBufferToImage(once.commands(), source.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    // Prism's passes sample scene textures in SHADER_READ_ONLY_OPTIMAL; the host waits for
    // this upload before its first frame, so no later barrier is needed.
    imageBarrier(once.commands(), image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    images_.push_back(image);
    // Uploaded and waited for before any frame: in SHADER_READ_ONLY_OPTIMAL, nothing pending.
    prism::graph::TextureDesc desc;
    desc.type =
        type == VK_IMAGE_TYPE_3D ? prism::graph::TextureType::Tex3D : prism::graph::TextureType::Tex2D;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = extent.width;
    desc.height = extent.height;
    desc.depth = extent.depth;
    sceneImages_.push_back({image.image, desc, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
  };
  for (size_t i = 0; i < rgba.size(); ++i) {
    uploadImage(rgba[i], VK_IMAGE_TYPE_2D, {extents[i].width, extents[i].height, 1}, VK_IMAGE_VIEW_TYPE_2D);
  }
  once.submitAndWait();
  for (HostBuffer& buffer : staging) destroyBuffer(device, buffer);
  return {};
}

prism::math::ViewCamera HostScene::camera(float aspect) const {
  return prism::math::cameraFromWorld(cameraWorld_, cameraYfov_,
                                      cameraAspect_ > 0.0f ? cameraAspect_ : aspect, cameraNear_, cameraFar_);
}

void HostScene::destroy(const HostDevice& device) {
  for (HostBuffer* buffer : {&vertices_, &indices_, &materials_, &transforms_, &lights_}) {
    if (buffer->buffer != VK_NULL_HANDLE) destroyBuffer(device, *buffer);
  }
  for (HostImage& image : images_) destroyImage(device, image);
  for (VkSampler sampler : samplers_) vkDestroySampler(device.device, sampler, nullptr);
  images_.clear();
  samplers_.clear();
}
