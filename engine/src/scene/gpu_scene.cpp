#include "prism/scene/gpu_scene.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "graph/texture_io.hpp"
#include "prism/try.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"

namespace prism::scene {
namespace {

VkSamplerAddressMode addressMode(Wrap wrap) {
  switch (wrap) {
    case Wrap::ClampToEdge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case Wrap::MirroredRepeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}

VkFilter filter(Filter f) { return f == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

// Where the scene's uploads go: submissions of Prism's own, each waited for (headless),
// or a command buffer the host submits, their staging kept until it has completed.
struct Uploads {
  vk::ContextState& state;
  VkCommandBuffer commands;  // VK_NULL_HANDLE: submit and wait
  std::vector<vk::Buffer>& staging;

  Status buffer(const vk::Buffer& buffer, std::span<const std::byte> bytes) const {
    if (commands == VK_NULL_HANDLE) return vk::uploadBuffer(state, buffer, bytes);
    return vk::recordBufferUpload(state, commands, buffer, bytes, staging);
  }
  // Mip 0 of a one-layer image, which then rests sampled.
  Status image(const vk::Image& image, std::span<const std::byte> texels) const {
    if (commands == VK_NULL_HANDLE) return vk::uploadImage(state, image, 0, 0, texels, graph::kSampledRest);
    return vk::recordImageUpload(state, commands, image, 0, 0, texels, graph::kSampledRest, staging);
  }
};

template <typename T>
Result<vk::Buffer> uploadPool(const Uploads& uploads, const std::vector<T>& items, VkBufferUsageFlags usage,
                              std::string_view name) {
  const VkDeviceSize bytes = std::max<VkDeviceSize>(sizeof(T), items.size() * sizeof(T));
  PRISM_TRY_ASSIGN(vk::Buffer buffer,
                   vk::createBuffer(uploads.state, {bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT}, name));
  PRISM_TRY(uploads.buffer(buffer, std::as_bytes(std::span(items))));
  return buffer;
}

// An RGBA16F 2D texture of `image`, resting sampled.
Result<vk::Image> uploadTexture(const Uploads& uploads, const ImageRgba32f& image, const std::string& name) {
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  desc.extent = {image.width, image.height, 1};
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  PRISM_TRY_ASSIGN(vk::Image texture, vk::createImage(uploads.state, desc, name));
  std::vector<uint16_t> halves(image.pixels.size());
  for (size_t i = 0; i < halves.size(); ++i) halves[i] = glm::packHalf1x16(image.pixels[i]);
  PRISM_TRY(uploads.image(texture, std::as_bytes(std::span(halves))));
  return texture;
}

// An RGBA16F 3D texture of `volume`, resting sampled.
Result<vk::Image> uploadVolume(const Uploads& uploads, const Volume& volume, const std::string& name) {
  vk::ContextState& state = uploads.state;
  const std::string size =
      std::to_string(volume.width) + "x" + std::to_string(volume.height) + "x" + std::to_string(volume.depth);
  const uint32_t limit = state.properties.limits.maxImageDimension3D;
  if (std::max({volume.width, volume.height, volume.depth}) > limit)
    return Error{name + ": " + size + " exceeds the device's 3D image limit of " + std::to_string(limit)};
  const size_t voxels = size_t(volume.width) * volume.height * volume.depth;
  if (voxels == 0 || volume.voxels.size() != voxels)
    return Error{name + ": " + std::to_string(volume.voxels.size()) + " voxels for a " + size + " volume"};
  vk::ImageDesc desc;
  desc.type = VK_IMAGE_TYPE_3D;
  desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  desc.extent = {volume.width, volume.height, volume.depth};
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  PRISM_TRY_ASSIGN(vk::Image image, vk::createImage(state, desc, name));
  std::vector<uint16_t> halves(voxels * 4);
  for (size_t i = 0; i < voxels; ++i) {
    for (int c = 0; c < 4; ++c) halves[i * 4 + c] = glm::packHalf1x16(volume.voxels[i][c]);
  }
  PRISM_TRY(uploads.image(image, std::as_bytes(std::span(halves))));
  return image;
}

// The world-space centre of a primitive's bounding box.
// The primitive's draw: its object-space bounds and their world centre.
Draw primitiveDraw(const Scene& scene, const Primitive& primitive, const glm::mat4& world) {
  Draw draw{world, glm::vec3(world[3]), primitive.firstIndex, primitive.indexCount, primitive.material};
  if (primitive.indexCount == 0) return draw;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (uint32_t i = 0; i < primitive.indexCount; ++i) {
    const glm::vec3& p = scene.vertices[scene.indices[primitive.firstIndex + i]].position;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  draw.centre = glm::vec3(world * glm::vec4(0.5f * (lo + hi), 1.0f));
  draw.boundsMin = lo;
  draw.boundsMax = hi;
  return draw;
}

}  // namespace

struct GpuScene::Impl {
  vk::Buffer vertices, indices, materials, drawTransforms, lights;
  uint32_t lightCount = 0;
  bool discLights = false;
  VkDeviceSize materialStride = sizeof(GpuMaterial);
  std::vector<vk::Image> images;
  std::vector<vk::ImageView> views;
  std::vector<vk::Sampler> samplers;  // one per scene texture, then the default
  std::vector<vk::Image> volumes;     // the scene's, then a white voxel
  std::vector<vk::ImageView> volumeViews;
  vk::Sampler volumeSampler;
  std::vector<Draw> draws;
  std::vector<MaterialTextures> materialTextures;
  std::vector<MaterialInfo> materialInfo;
  std::vector<SceneImage> sceneImages;  // images and volumes as the passes import them
  std::vector<vk::Buffer> staging;      // recorded uploads: until releaseStaging()
  bool recorded = false;            // uploaded by a host's command buffer
};

Result<GpuScene> GpuScene::upload(Context& context, const Scene& scene) {
  if (!context.headless())
    return Error{
        "GpuScene::upload: a host context records uploads (GpuScene::record), Prism never submits there"};
  return create(context, scene, VK_NULL_HANDLE);
}

Result<GpuScene> GpuScene::record(Context& context, const Scene& scene, VkCommandBuffer commands) {
  if (commands == VK_NULL_HANDLE) return Error{"GpuScene::record: no command buffer"};
  return create(context, scene, commands);
}

void GpuScene::releaseStaging() {
  impl_->staging.clear();
  impl_->recorded = false;
  for (SceneImage& image : impl_->sceneImages)
    image.state = {image.state.layout, VK_PIPELINE_STAGE_2_NONE, 0};
}

Result<GpuScene> GpuScene::create(Context& context, const Scene& scene, VkCommandBuffer commands) {
  vk::ContextState& state = vk::stateOf(context);
  auto impl = std::make_shared<Impl>();
  Impl& gpu = *impl;
  gpu.recorded = commands != VK_NULL_HANDLE;
  const Uploads uploads{state, commands, gpu.staging};
  PRISM_TRY_ASSIGN(gpu.vertices,
                   uploadPool(uploads, scene.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "scene.vertices"));
  PRISM_TRY_ASSIGN(gpu.indices,
                   uploadPool(uploads, scene.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "scene.indices"));

  const VkDeviceSize alignment =
      std::max<VkDeviceSize>(1, state.properties.limits.minUniformBufferOffsetAlignment);
  gpu.materialStride = (sizeof(GpuMaterial) + alignment - 1) / alignment * alignment;
  std::vector<std::byte> materials(std::max<size_t>(1, scene.materials.size()) * gpu.materialStride);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const GpuMaterial material = packMaterial(scene.materials[i]);
    std::memcpy(materials.data() + i * gpu.materialStride, &material, sizeof(material));
  }
  PRISM_TRY_ASSIGN(gpu.materials,
                   uploadPool(uploads, materials, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "scene.materials"));
  std::vector<GpuLight> lights;
  for (const Light& light : scene.lights) lights.push_back(packLight(light));
  gpu.lightCount = uint32_t(lights.size());
  gpu.discLights = std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& light) {
    return light.type == LightType::Directional && light.angularRadius > 0.0f;
  });
  if (lights.empty()) lights.push_back({});
  PRISM_TRY_ASSIGN(gpu.lights,
                   uploadPool(uploads, lights, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "scene.lights"));

  // Images: sRGB-encoded ones (used as colour) are decoded to linear at upload.
  std::vector<bool> srgb(scene.images.size(), false);
  for (const Texture& texture : scene.textures) {
    if (texture.image < srgb.size() && texture.srgb) srgb[texture.image] = true;
  }
  std::vector<ImageRgba32f> images = scene.images;
  images.push_back(ImageRgba32f::filled(1, 1, 1, 1, 1, 1));  // the default white texel
  for (size_t i = 0; i < images.size(); ++i) {
    ImageRgba32f& image = images[i];
    if (i < srgb.size() && srgb[i]) {
      for (size_t p = 0; p < image.pixels.size(); ++p) {
        if (p % 4 != 3) image.pixels[p] = srgbToLinear(image.pixels[p]);
      }
    }
    const std::string name = "scene.image" + std::to_string(i);
    PRISM_TRY_ASSIGN(vk::Image uploaded, uploadTexture(uploads, image, name));
    PRISM_TRY_ASSIGN(vk::ImageView view, vk::createImageView(state, uploaded, name + ".view"));
    gpu.images.push_back(std::move(uploaded));
    gpu.views.push_back(std::move(view));
  }

  std::vector<Texture> textures = scene.textures;
  textures.push_back(Texture{uint32_t(images.size() - 1)});  // default: white, linear, repeat
  for (size_t i = 0; i < textures.size(); ++i) {
    const Texture& texture = textures[i];
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter(texture.magFilter);
    info.minFilter = filter(texture.minFilter);
    info.mipmapMode =
        texture.mipFilter == Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = addressMode(texture.wrapU);
    info.addressModeV = addressMode(texture.wrapV);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    PRISM_TRY_ASSIGN(vk::Sampler sampler,
                     vk::createSampler(state, info, "scene.sampler" + std::to_string(i)));
    gpu.samplers.push_back(std::move(sampler));
  }

  std::vector<Volume> volumes = scene.volumes;
  volumes.push_back({1, 1, 1, {glm::vec4(1.0f)}});  // the default white voxel
  for (size_t i = 0; i < volumes.size(); ++i) {
    const std::string name = "scene.volume" + std::to_string(i);
    PRISM_TRY_ASSIGN(vk::Image uploaded, uploadVolume(uploads, volumes[i], name));
    PRISM_TRY_ASSIGN(vk::ImageView view, vk::createImageView(state, uploaded, name + ".view"));
    gpu.volumes.push_back(std::move(uploaded));
    gpu.volumeViews.push_back(std::move(view));
  }
  // Uploads leave every image in SHADER_READ_ONLY_OPTIMAL: waited for (nothing pending), or
  // recorded, with the copies made visible to compute and fragment sampling.
  const ResourceState resting = gpu.recorded
                                    ? graph::kSampledRest
                                    : ResourceState{graph::kSampledRest.layout, VK_PIPELINE_STAGE_2_NONE, 0};
  auto sceneImage = [&resting](const vk::Image& image) {
    const vk::ImageDesc& d = image.desc();
    graph::TextureDesc desc;
    desc.type = d.type == VK_IMAGE_TYPE_3D ? graph::TextureType::Tex3D : graph::TextureType::Tex2D;
    desc.format = d.format;
    desc.width = d.extent.width;
    desc.height = d.extent.height;
    desc.depth = d.extent.depth;
    return SceneImage{image.get(), desc, d.usage, resting};
  };
  for (const vk::Image& image : gpu.images) gpu.sceneImages.push_back(sceneImage(image));
  for (const vk::Image& volume : gpu.volumes) gpu.sceneImages.push_back(sceneImage(volume));
  {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    PRISM_TRY_ASSIGN(gpu.volumeSampler, vk::createSampler(state, info, "scene.volume_sampler"));
  }

  const auto defaultTexture = uint32_t(textures.size() - 1);
  auto bind = [&](const TextureRef& ref, VkImageView& view, VkSampler& sampler) {
    const uint32_t t = ref.texture >= 0 && uint32_t(ref.texture) < scene.textures.size()
                           ? uint32_t(ref.texture)
                           : defaultTexture;
    view = gpu.views[textures[t].image].get();
    sampler = gpu.samplers[t].get();
  };
  for (const Material& m : scene.materials) {
    MaterialTextures bound{};
    bind(m.baseColorTexture, bound.baseColor, bound.baseColorSampler);
    bind(m.emissiveTexture, bound.emissive, bound.emissiveSampler);
    bind(m.metallicRoughnessTexture, bound.metallicRoughness, bound.metallicRoughnessSampler);
    bind(m.occlusionTexture, bound.occlusion, bound.occlusionSampler);
    bind(m.normalTexture, bound.normal, bound.normalSampler);
    bind(m.heightTexture, bound.height, bound.heightSampler);
    bind(m.specularTexture, bound.specular, bound.specularSampler);
    bind(m.lightMapTexture, bound.lightMap, bound.lightMapSampler);
    bind(m.specularColorTexture, bound.specularColor, bound.specularColorSampler);
    bind(m.transmissionTexture, bound.transmission, bound.transmissionSampler);
    bind(m.thicknessTexture, bound.thickness, bound.thicknessSampler);
    const bool hasVolume =
        m.volumeTexture.volume >= 0 && size_t(m.volumeTexture.volume) < scene.volumes.size();
    bound.volume = gpu.volumeViews[hasVolume ? size_t(m.volumeTexture.volume) : scene.volumes.size()].get();
    bound.volumeSampler = gpu.volumeSampler.get();
    gpu.materialTextures.push_back(bound);
    MaterialInfo info = materialInfo(m);
    if (!hasVolume) info.surfaceTextures &= ~2u;
    gpu.materialInfo.push_back(info);
  }

  for (const Instance& instance : scene.instances) {
    for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
      gpu.draws.push_back(primitiveDraw(scene, primitive, instance.world));
    }
  }
  std::vector<GpuDrawTransform> transforms;
  for (const Draw& draw : gpu.draws) transforms.push_back(drawTransform(draw.world));
  PRISM_TRY_ASSIGN(gpu.drawTransforms, uploadPool(uploads, transforms, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                  "scene.draw_transforms"));
  GpuScene uploaded;
  uploaded.impl_ = std::move(impl);
  return uploaded;
}

}  // namespace prism::scene

namespace prism::scene {

SceneView GpuScene::view() const {
  const Impl& gpu = *impl_;
  auto whole = [](const vk::Buffer& buffer) { return SceneBuffer{buffer.get(), buffer.size()}; };
  SceneView view;
  view.vertices = whole(gpu.vertices);
  view.indices = whole(gpu.indices);
  view.materials = whole(gpu.materials);
  view.materialStride = gpu.materialStride;
  view.drawTransforms = whole(gpu.drawTransforms);
  view.lights = whole(gpu.lights);
  view.lightCount = gpu.lightCount;
  view.discLights = gpu.discLights;
  view.draws = gpu.draws;
  view.materialTextures = gpu.materialTextures;
  view.materialInfo = gpu.materialInfo;
  view.images = gpu.sceneImages;
  // Uploads Prism waited for leave nothing pending; recorded ones were last transfers.
  if (gpu.recorded) view.bufferState = stateAfter(accessInfo(Access::TransferDst));
  return view;
}

const std::vector<Draw>& GpuScene::draws() const { return impl_->draws; }
const MaterialInfo& GpuScene::info(uint32_t material) const { return impl_->materialInfo[material]; }

}  // namespace prism::scene
