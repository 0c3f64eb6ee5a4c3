// Frame graph resource declarations: typed, versioned handles, descriptions, and
// subresource ranges (mip range x layer range).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "prism/access.hpp"

namespace prism::graph {

using prism::Access;
using prism::AccessInfo;
using prism::accessInfo;
using prism::ResourceState;

constexpr uint32_t kInvalidIndex = ~0u;

// A version of a texture: every write returns a new one, so passes that use it are
// ordered after the writer. Handles from an older version can no longer be used.
struct Texture {
  uint32_t node = kInvalidIndex;
  bool valid() const { return node != kInvalidIndex; }
  friend bool operator==(Texture, Texture) = default;
};

struct Buffer {
  uint32_t node = kInvalidIndex;
  bool valid() const { return node != kInvalidIndex; }
  friend bool operator==(Buffer, Buffer) = default;
};

enum class TextureType { Tex2D, Array2D, Cube, Tex3D };

// Radiance (environments, cubes, the probe's levels, HDR colour targets) is float32:
// photographed suns reach 1e5-1e9, past half-float's 65,504, beside skies of about 1.
inline constexpr VkFormat kRadianceFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

struct TextureDesc {
  TextureType type = TextureType::Tex2D;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t depth = 1;  // Tex3D only
  uint32_t mipLevels = 1;
  uint32_t layers = 1;   // Cube: 6 (faces +X,-X,+Y,-Y,+Z,-Z)
  uint32_t samples = 1;  // > 1: a multisampled Tex2D attachment of one mip and layer
  friend bool operator==(const TextureDesc&, const TextureDesc&) = default;

  static TextureDesc image2D(VkFormat format, uint32_t width, uint32_t height, uint32_t mips = 1);
  static TextureDesc multisampled2D(VkFormat format, uint32_t width, uint32_t height, uint32_t samples);
  // Mip levels of a full chain down to 1 texel for `largestExtent` (256 -> 9).
  static uint32_t fullMipCount(uint32_t largestExtent);
  static TextureDesc cube(VkFormat format, uint32_t size, uint32_t mips = 1);
};

struct BufferDesc {
  VkDeviceSize size = 0;
  friend bool operator==(const BufferDesc&, const BufferDesc&) = default;
};

// A block of mips x layers. kAll means "to the end" and is resolved at declaration.
struct Subresource {
  static constexpr uint32_t kAll = ~0u;
  uint32_t baseMip = 0;
  uint32_t mipCount = kAll;
  uint32_t baseLayer = 0;
  uint32_t layerCount = kAll;
  friend bool operator==(const Subresource&, const Subresource&) = default;

  static Subresource all() { return {}; }
  static Subresource mip(uint32_t mip) { return {mip, 1, 0, kAll}; }
  static Subresource layer(uint32_t layer) { return {0, kAll, layer, 1}; }
  static Subresource mipLayer(uint32_t mip, uint32_t layer) { return {mip, 1, layer, 1}; }
};

// A host image the graph uses but does not own. Prism barriers from `entry` and leaves
// the image in `exit` (by default the state it came in). An exit layout of UNDEFINED or
// PREINITIALIZED is a compile error naming the image and its last pass (no image can be
// left so). With an UNDEFINED entry (no content) and no exit, each subresource is left as
// its last use left it: that access's state (prism::stateAfter(accessInfo(access))).
struct ImportedTexture {
  VkImage image = VK_NULL_HANDLE;
  TextureDesc desc;
  VkImageUsageFlags usage = 0;  // what the host created it with
  ResourceState entry;
  bool hasExit = false;
  ResourceState exit;
  bool readOnly = false;  // writing it is a declaration error
};

struct ImportedBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  BufferDesc desc;
  VkBufferUsageFlags usage = 0;
  ResourceState entry;
  bool hasExit = false;
  ResourceState exit;
  bool readOnly = false;
};

enum class AttachmentLoad {
  Preserve,  // keep what is there: LOAD, or DONT_CARE when nothing defined is there yet
  Clear,     // clear to the given value
  Discard,   // previous content is not needed
};

struct ColorAttachment {
  AttachmentLoad load = AttachmentLoad::Preserve;
  VkClearColorValue clear{};
};

struct DepthAttachment {
  AttachmentLoad load = AttachmentLoad::Clear;
  float clearDepth = 1.0f;
};

}  // namespace prism::graph
