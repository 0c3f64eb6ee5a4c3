#include "prism/passes/cubemap_capture.hpp"

#include <glm/mat4x4.hpp>

#include <cmath>
#include <string>

#include "passes/default_textures.hpp"
#include "passes/scene_imports.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"
#include "vk/resources.hpp"

namespace prism::passes {
namespace {

// shaders/common/capture_push.glsl
struct CapturePush {
  glm::mat4 model;
  glm::vec4 probeNear;
  glm::vec4 skyColor;
  float far;
  uint32_t faceBase;
  uint32_t material;
  uint32_t skyMode;
};
static_assert(sizeof(CapturePush) == 112);

constexpr uint32_t kAllFaces = 0x3F;
constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// Why `settings` cannot be captured; empty when they can.
std::string settingsProblem(const CaptureSettings& settings) {
  const glm::vec3& p = settings.probe;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    return "probe position is not finite";
  if (!(settings.near > 0.0f) || !(settings.far > settings.near) || !std::isfinite(settings.far)) {
    return "near " + std::to_string(settings.near) + " and far " + std::to_string(settings.far) +
           ": expected 0 < near < far, both finite";
  }
  return {};
}

struct CaptureData {
  graph::Texture cube, depth;
  SceneBuffers buffers;
};

// The view with the buffers the graph resolved (the same ones, barriered).
SceneView resolvedView(const SceneView& scene, const CaptureData& d, graph::PassContext& pass) {
  SceneView view = scene;
  if (view.draws.empty()) return view;
  view.vertices.buffer = pass.buffer(d.buffers.vertices);
  view.indices.buffer = pass.buffer(d.buffers.indices);
  view.materials.buffer = pass.buffer(d.buffers.materials);
  return view;
}

void setViewport(const vk::Dispatch& vk, VkCommandBuffer commands, uint32_t size) {
  const VkViewport viewport{0, 0, float(size), float(size), 0, 1};
  const VkRect2D scissor{{0, 0}, {size, size}};
  vk.vkCmdSetViewport(commands, 0, 1, &viewport);
  vk.vkCmdSetScissor(commands, 0, 1, &scissor);
}

}  // namespace

struct CubemapCapture::Impl {
  vk::ContextState* state = nullptr;
  vk::DescriptorSetLayout setLayout;
  vk::PipelineLayout pipelineLayout;
  vk::Pipeline scenePipelines[3];  // by CaptureMode
  vk::Pipeline skyPipelines[3];
  DefaultTextures defaults;  // for the slots a material leaves empty
};

Result<CubemapCapture> CubemapCapture::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  CubemapCapture pass;
  pass.impl_ = std::make_shared<Impl>();
  pass.impl_->state = &state;
  PRISM_TRY_ASSIGN(pass.impl_->defaults, DefaultTextures::create(state, "capture"));
  const VkDescriptorSetLayoutBinding bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  PRISM_TRY_ASSIGN(pass.impl_->setLayout,
                   vk::createDescriptorSetLayout(state, bindings, "capture.set_layout", true));
  const VkDescriptorSetLayout setLayout = pass.impl_->setLayout.get();
  const VkPushConstantRange push{kPushStages, 0, sizeof(CapturePush)};
  PRISM_TRY_ASSIGN(pass.impl_->pipelineLayout,
                   vk::createPipelineLayout(state, {&setLayout, 1}, {&push, 1}, "capture.pipeline_layout"));
  const char* suffixes[3] = {".per_face", ".layered", ".multiview"};
  for (int mode = 0; mode < 3; ++mode) {
    const bool layered = CaptureMode(mode) == CaptureMode::Layered;
    vk::GraphicsPipelineDesc scene;
    scene.vertexShader = layered ? "capture_layered.vert" : "capture.vert";
    scene.fragmentShader = "capture.frag";
    scene.colorFormats = {kColorFormat};
    scene.depthFormat = kDepthFormat;
    scene.depthTest = scene.depthWrite = true;
    scene.viewMask = CaptureMode(mode) == CaptureMode::Multiview ? kAllFaces : 0;
    scene.vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    scene.vertexAttributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                              {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                              {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
                              {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
                              {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv1)}};
    const std::string suffix = suffixes[mode];
    PRISM_TRY_ASSIGN(
        pass.impl_->scenePipelines[mode],
        vk::createGraphicsPipeline(state, pass.impl_->pipelineLayout.get(), scene, "capture.scene" + suffix));
    vk::GraphicsPipelineDesc sky;
    sky.vertexShader = layered ? "capture_sky_layered.vert" : "capture_sky.vert";
    sky.fragmentShader = "capture_sky.frag";
    sky.colorFormats = {kColorFormat};
    sky.depthFormat = kDepthFormat;
    sky.viewMask = scene.viewMask;
    PRISM_TRY_ASSIGN(
        pass.impl_->skyPipelines[mode],
        vk::createGraphicsPipeline(state, pass.impl_->pipelineLayout.get(), sky, "capture.sky" + suffix));
  }
  return pass;
}

void CubemapCapture::record(VkCommandBuffer commands, const SceneView& scene, const CaptureSettings& settings,
                            uint32_t faceBase) const {
  const vk::Dispatch& vk = impl_->state->vk;
  const auto mode = uint32_t(settings.mode);
  const uint32_t instances = settings.mode == CaptureMode::Layered ? 6 : 1;  // one per face
  CapturePush push{glm::mat4(1.0f),
                   glm::vec4(settings.probe, settings.near),
                   settings.skyColor,
                   settings.far,
                   faceBase,
                   0,
                   uint32_t(settings.sky)};
  vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->skyPipelines[mode].get());
  vk.vkCmdPushConstants(commands, impl_->pipelineLayout.get(), kPushStages, 0, sizeof(push), &push);
  vk.vkCmdDraw(commands, 3, instances, 0, 0);
  if (scene.draws.empty()) return;

  vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->scenePipelines[mode].get());
  const VkBuffer vertices = scene.vertices.buffer;
  const VkDeviceSize offset = 0;
  vk.vkCmdBindVertexBuffers(commands, 0, 1, &vertices, &offset);
  vk.vkCmdBindIndexBuffer(commands, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  for (const Draw& draw : scene.draws) {
    const MaterialTextures textures = impl_->defaults.fill(scene.textures(draw.material));
    vk::PushDescriptors()
        .uniformBuffer(0, scene.materials.buffer, draw.material * scene.materialStride, sizeof(GpuMaterial))
        .sampledImage(1, textures.baseColor, textures.baseColorSampler)
        .sampledImage(2, textures.emissive, textures.emissiveSampler)
        .sampledImage(3, textures.normal, textures.normalSampler)
        .sampledImage(4, textures.height, textures.heightSampler)
        .sampledImage(5, textures.lightMap, textures.lightMapSampler)
        .sampledImage(6, textures.volume, textures.volumeSampler)
        .push(*impl_->state, commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipelineLayout.get());
    push.model = draw.world;
    push.material = draw.material;
    vk.vkCmdPushConstants(commands, impl_->pipelineLayout.get(), kPushStages, 0, sizeof(push), &push);
    vk.vkCmdDrawIndexed(commands, draw.indexCount, instances, draw.firstIndex, 0, 0);
  }
}

graph::Texture CubemapCapture::add(graph::FrameGraph& graph, const SceneView& scene,
                                   const CaptureSettings& settings, graph::Texture cube) const {
  const std::string problem = settingsProblem(settings);
  if (settings.mode == CaptureMode::PerFace) {  // the problem once, on the first face
    for (uint32_t face = 0; face < 6; ++face)
      cube = addFace(graph, scene, settings, cube, face, face == 0 ? problem : std::string());
    return cube;
  }
  impl_->defaults.addInitialization(graph);
  const uint32_t size = graph.textureDesc(cube).width;
  const graph::TextureDesc depthDesc{graph::TextureType::Array2D, kDepthFormat, size, size, 1, 1, 6};
  const bool multiview = settings.mode == CaptureMode::Multiview;
  return graph
      .addPass<CaptureData>(
          multiview ? "capture.multiview" : "capture.layered",
          [&](graph::Builder& b, CaptureData& d) {
            if (!problem.empty()) b.fail(problem);
            d.cube = b.colorAttachment(cube, {graph::AttachmentLoad::Clear, {}}, {0, 1, 0, 6});
            d.depth = b.depthAttachment(b.create("capture.depth", depthDesc), {}, {0, 1, 0, 6});
            d.buffers = readSceneBuffers(b, scene, false);
            if (multiview) b.multiview(kAllFaces);
          },
          [this, scene, settings, size](const CaptureData& d, graph::PassContext& pass) {
            setViewport(impl_->state->vk, pass.commands(), size);
            record(pass.commands(), resolvedView(scene, d, pass), settings, 0);
          })
      .cube;
}

graph::Texture CubemapCapture::addFace(graph::FrameGraph& graph, const SceneView& scene,
                                       const CaptureSettings& settings, graph::Texture cube,
                                       uint32_t face) const {
  return addFace(graph, scene, settings, cube, face,
                 face < 6 ? settingsProblem(settings) : "face " + std::to_string(face) + " of 6");
}

graph::Texture CubemapCapture::addFace(graph::FrameGraph& graph, const SceneView& scene,
                                       const CaptureSettings& settings, graph::Texture cube, uint32_t face,
                                       const std::string& problem) const {
  impl_->defaults.addInitialization(graph);
  const uint32_t size = graph.textureDesc(cube).width;
  const graph::TextureDesc depthDesc = graph::TextureDesc::image2D(kDepthFormat, size, size);
  CaptureSettings perFace = settings;
  perFace.mode = CaptureMode::PerFace;
  return graph
      .addPass<CaptureData>(
          "capture.face" + std::to_string(face),
          [&](graph::Builder& b, CaptureData& d) {
            if (!problem.empty()) b.fail(problem);
            d.cube = b.colorAttachment(cube, {graph::AttachmentLoad::Clear, {}},
                                       graph::Subresource::mipLayer(0, face));
            d.depth = b.depthAttachment(b.create("capture.depth", depthDesc));
            d.buffers = readSceneBuffers(b, scene, false);
          },
          [this, scene, perFace, face, size](const CaptureData& d, graph::PassContext& pass) {
            setViewport(impl_->state->vk, pass.commands(), size);
            record(pass.commands(), resolvedView(scene, d, pass), perFace, face);
          })
      .cube;
}

}  // namespace prism::passes
