// What the forward and capture passes draw: a plain view of geometry, materials and
// lights on the GPU, plus what each draw needs on the CPU (pipeline choice, cull mode,
// blended order). Prism's scene::GpuScene is one producer of it; a host engine can fill
// one from its own buffers. Every buffer and span must outlive the frame graph's
// execution.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <limits>
#include <span>

#include "prism/access.hpp"
#include "prism/graph/resources.hpp"

namespace prism {

// The vertex layout, binding 0 at this stride: locations 0 position, 1 normal, 2 uv,
// 3 tangent, 4 uv1. Triangles wind counter-clockwise seen from their front (glTF's
// convention, in Prism's right-handed, +Y up world); back faces are culled unless the
// material is double-sided.
struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz along +u, w: bitangent = w (normal x tangent)
  glm::vec2 uv1{0.0f};                        // the second uv set (glTF TEXCOORD_1): light maps
};

enum class ShadingModel : uint8_t {
  MetalRough,  // glTF core PBR (with transmission, volume, IOR and dispersion)
  Classic,     // the textbook local model: ambient + Phong diffuse/specular + reflected + transmitted
};

// Parallax mapping: the height map as a relief hanging displacementScale (world units)
// below the polygon, found along the view ray in the fragment shader.
enum class Parallax : uint8_t {
  None,
  Offset,     // one step (with offset limiting)
  Occlusion,  // ray march in layers, linear refinement between the last two
  Relief,     // ray march, then binary search
};

// How the height map moves geometry (not just the shading normal).
enum class Displacement : uint8_t {
  None,
  Tessellation,  // tessellation shaders subdivide to ~displacementEdgePixels and displace
  Vertex,        // the vertex shader displaces the mesh's own vertices (pre-tessellated meshes)
};

// glTF alphaMode: MASK cuts out where base-colour alpha < alphaCutoff (alpha to coverage
// under MSAA); BLEND composites over what is behind (drawn after the opaque scene and the
// sky, back to front by draw centre, without writing depth).
enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

// The layout of shaders/common/material.glsl's Material (a uniform block per draw, all
// vec4: std140 and std430 agree), member by member: names and offsets are checked against
// the compiled shaders (tests/unit/material_layout_test.cpp). packMaterial fills it.
struct GpuMaterial {
  glm::vec4 baseColor;
  glm::vec4 emissive;  // w: occlusion strength
  glm::vec4 params;    // metallic, roughness, checker, shading model
  glm::vec4 baseTransform;
  glm::vec4 emissiveTransform;
  glm::vec4 metalRoughTransform;
  glm::vec4 occlusionTransform;
  glm::vec4 rotations;
  glm::vec4 transmission;  // transmission, ior, thickness, dispersion
  glm::vec4 attenuation;   // colour, distance
  glm::vec4 classic0;      // ambient, diffuse, specular, shininess
  glm::vec4 classic1;      // reflection, transmission, white mix, texture bits (material.glsl kHas*)
  glm::vec4 normalTransform;
  glm::vec4 heightTransform;
  glm::vec4 detail;        // normal scale, bump scale, normal rotation, height rotation
  glm::vec4 displacement;  // scale, bias, target edge pixels, mode (Displacement)
  glm::vec4 alpha;         // cutoff, specular factor, specular map rotation, alpha mode (AlphaMode)
  glm::vec4 specularTransform;
  glm::vec4 proceduralA;   // colour A, scale
  glm::vec4 proceduralB;   // colour B, octaves
  glm::vec4 volumeScale;   // w: procedural pattern
  glm::vec4 volumeOffset;  // w: parallax self-shadowing
  glm::vec4 lightMapTransform;
  glm::vec4 lightMap;       // factor, rotation
  glm::vec4 specularColor;  // rgb, w specular colour map rotation
  glm::vec4 specularColorTransform;
  glm::vec4 transmissionTransform;  // KHR_materials_transmission's texture
  glm::vec4 thicknessTransform;     // KHR_materials_volume's texture
  glm::vec4 transmissionMaps;       // transmission and thickness map rotations, 0, 0
};
static_assert(sizeof(GpuMaterial) == 464);

// One indexed draw of the view's index buffer.
struct Draw {
  glm::mat4 world;
  glm::vec3 centre;  // world-space centre of its bounds (sorting blended draws)
  uint32_t firstIndex;
  uint32_t indexCount;
  uint32_t material;
  // Its vertices' bounds in object space (before `world`): the forward pass blends only the
  // local probes whose influence boxes overlap them in the world (so they must hold the
  // refraction exits of a solid transmissive draw too). Unbounded by default: every probe.
  glm::vec3 boundsMin{-std::numeric_limits<float>::infinity()};
  glm::vec3 boundsMax{std::numeric_limits<float>::infinity()};
};

// The std430 layout of shaders/forward.vert's DrawTransform: one per Draw.
struct GpuDrawTransform {
  glm::mat4 world;
  glm::mat4 normal;  // inverse transpose of world's 3x3, in a mat4 for alignment; [3][3]: sign of det
};

// The std430 layout of shaders/common/lights.glsl's Light.
struct GpuLight {
  glm::vec4 positionType;    // xyz position, w type (0 directional, 1 point, 2 spot)
  glm::vec4 directionRange;  // xyz where it shines, w range (0: unlimited)
  glm::vec4 color;           // rgb colour x intensity
  glm::vec4 cone;            // spot: angle scale and offset (KHR_lights_punctual); directional: z angular radius
};

// What a material's textures bind to (a white texel where it has none).
struct MaterialTextures {
  VkImageView baseColor = VK_NULL_HANDLE;
  VkSampler baseColorSampler = VK_NULL_HANDLE;
  VkImageView emissive = VK_NULL_HANDLE;
  VkSampler emissiveSampler = VK_NULL_HANDLE;
  VkImageView metallicRoughness = VK_NULL_HANDLE;
  VkSampler metallicRoughnessSampler = VK_NULL_HANDLE;
  VkImageView occlusion = VK_NULL_HANDLE;
  VkSampler occlusionSampler = VK_NULL_HANDLE;
  VkImageView normal = VK_NULL_HANDLE;
  VkSampler normalSampler = VK_NULL_HANDLE;
  VkImageView height = VK_NULL_HANDLE;
  VkSampler heightSampler = VK_NULL_HANDLE;
  VkImageView specular = VK_NULL_HANDLE;
  VkSampler specularSampler = VK_NULL_HANDLE;
  VkImageView lightMap = VK_NULL_HANDLE;
  VkSampler lightMapSampler = VK_NULL_HANDLE;
  VkImageView volume = VK_NULL_HANDLE;  // 3D
  VkSampler volumeSampler = VK_NULL_HANDLE;
  VkImageView specularColor = VK_NULL_HANDLE;
  VkSampler specularColorSampler = VK_NULL_HANDLE;
  VkImageView transmission = VK_NULL_HANDLE;  // red: KHR_materials_transmission
  VkSampler transmissionSampler = VK_NULL_HANDLE;
  VkImageView thickness = VK_NULL_HANDLE;  // green: KHR_materials_volume
  VkSampler thicknessSampler = VK_NULL_HANDLE;
};

// What draw recording needs to know of a material on the CPU (pipeline and cull mode).
struct MaterialInfo {
  ShadingModel model = ShadingModel::MetalRough;
  bool transmissive = false;
  bool doubleSided = false;
  Displacement displacement = Displacement::None;
  bool surfaceDetail = false;  // a normal or height texture tilts the shading normal
  Parallax parallax = Parallax::None;
  AlphaMode alphaMode = AlphaMode::Opaque;
  // Bits: 1 procedural pattern, 2 volume texture, 4 light map, 8 specular colour map,
  // 16 transmission or thickness map.
  uint32_t surfaceTextures = 0;
  bool dispersive = false;  // transmissive with KHR_materials_dispersion: one IOR per colour channel
  bool thinWalled = false;  // transmissive without a volume (thickness 0): no refraction into a solid
  // Which textures the material may sample (GpuMaterial::classic1.w's bits, material.glsl
  // kHas*): the forward pipelines leave the others' code out. All by default; a material
  // that names its few pays only for those.
  uint32_t textures = 0xFFF;
};

// A buffer the passes read: the handle and the bytes of it in use.
struct SceneBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
};

// An image behind the views of MaterialTextures, and where it stands when the frame
// starts (its layout, the host's last use of it).
struct SceneImage {
  VkImage image = VK_NULL_HANDLE;
  graph::TextureDesc desc;  // the whole image (Tex2D or Tex3D)
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  ResourceState state{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
};

// The buffers and images enter each pass's frame graph as read-only imports in their
// states (the host's last write to them, say an update recorded just before the graph),
// so the graph barriers them like its own: images are sampled in SHADER_READ_ONLY_OPTIMAL
// and left in their state again.
struct SceneView {
  SceneBuffer vertices;   // Vertex records (VERTEX_BUFFER usage)
  SceneBuffer indices;    // uint32 indices into vertices (INDEX_BUFFER)
  SceneBuffer materials;  // one GpuMaterial every materialStride bytes (UNIFORM_BUFFER)
  VkDeviceSize materialStride = sizeof(GpuMaterial);  // a multiple of minUniformBufferOffsetAlignment
  SceneBuffer drawTransforms;  // one GpuDrawTransform per draw, std430 (STORAGE_BUFFER)
  SceneBuffer lights;          // GpuLight records, at least one element (STORAGE_BUFFER)
  uint32_t lightCount = 0;     // how many of them are real
  // Whether a directional light among them has a disc (GpuLight::cone.z > 0, a sun):
  // false compiles the disc's specular out of the forward pipelines.
  bool discLights = true;
  ResourceState bufferState;   // default: nothing pending
  std::span<const Draw> draws;
  std::span<const MaterialTextures> materialTextures;  // per material
  std::span<const MaterialInfo> materialInfo;          // per material
  std::span<const SceneImage> images;  // every image MaterialTextures views (empty: not tracked)

  // A material past the spans reads as the defaults (a draw naming it fails the pass that
  // draws it: its buffers and spans are checked against the draws).
  const MaterialInfo& info(uint32_t material) const {
    static const MaterialInfo none;
    return material < materialInfo.size() ? materialInfo[material] : none;
  }
  const MaterialTextures& textures(uint32_t material) const {
    static const MaterialTextures none;
    return material < materialTextures.size() ? materialTextures[material] : none;
  }
};

}  // namespace prism
