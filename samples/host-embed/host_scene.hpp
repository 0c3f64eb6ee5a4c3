// The host's own scene: a glTF file read with tinygltf into the host's buffers and images
// (not through Prism's scene), described to Prism as a prism::SceneView: vertices in
// Prism's stated layout, materials packed with prism::packMaterial, textures and samplers,
// punctual lights, draws. Uploaded once at start-up, before any frame.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>
#include <string>
#include <vector>

#include "host_device.hpp"
#include "prism/math/view_camera.hpp"
#include "prism/passes/scene_view.hpp"

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers only
};

struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

HostBuffer createBuffer(const HostDevice& device, VkDeviceSize size, VkBufferUsageFlags usage,
                        bool hostVisible);
void destroyBuffer(const HostDevice& device, HostBuffer& buffer);
HostImage createImage(const HostDevice& device, VkImageType type, VkFormat format, VkExtent3D extent,
                      VkImageUsageFlags usage, VkImageViewType viewType, VkImageAspectFlags aspect);
void destroyImage(const HostDevice& device, HostImage& image);

class HostScene {
 public:
  // Empty on success, else the problem (naming the file).
  std::string load(const HostDevice& device, const std::filesystem::path& gltf);
  void destroy(const HostDevice& device);

  const prism::SceneView& view() const { return view_; }
  // The file's first camera, for a viewport of `aspect`.
  prism::math::ViewCamera camera(float aspect) const;

 private:
  std::string upload(const HostDevice& device, const std::vector<std::vector<float>>& rgba16fImages,
                     const std::vector<VkExtent2D>& extents);

  HostBuffer vertices_, indices_, materials_, transforms_, lights_;
  std::vector<HostImage> images_;  // the file's, then a white texel; then a white voxel
  std::vector<VkSampler> samplers_;
  std::vector<prism::Draw> draws_;
  std::vector<prism::MaterialTextures> textures_;
  std::vector<prism::MaterialInfo> info_;
  std::vector<prism::SceneImage> sceneImages_;  // images_ as the passes import them
  prism::SceneView view_;
  glm::mat4 cameraWorld_{1.0f};
  float cameraYfov_ = 0.8f, cameraNear_ = 0.05f, cameraFar_ = 100.0f, cameraAspect_ = 0.0f;
};
