#include "prism/passes/forward.hpp"

#include <algorithm>
#include <string>

#include "passes/default_textures.hpp"
#include "passes/draw_probes.hpp"
#include "passes/irradiance_sh.hpp"
#include "passes/linear_sampler.hpp"
#include "passes/radiance_targets.hpp"
#include "passes/scene_imports.hpp"
#include "prism/try.hpp"
#include "vk/compute_program.hpp"
#include "vk/context_state.hpp"
#include "vk/formats.hpp"
#include "vk/pipelines.hpp"
#include "vk/push_descriptors.hpp"
#include "vk/resources.hpp"

namespace prism::passes {
namespace {

// shaders/common/forward_frame.glsl's Frame (std430).
struct FrameConstants {
  glm::mat4 viewProjection;
  glm::vec4 eye;  // w: the specular chain's last mip
  glm::vec4 boxMin;
  glm::vec4 boxMax;
  glm::vec4 probe;
  uint32_t options[4];  // diffuse source, multi-scatter, light count, local probe count
  glm::vec4 viewport;   // width, height, the local specular chain's last mip, ForwardDebugView
  glm::vec4 exposure;   // pre-exposure, 1 / the global probe's scale, 1 / the local probes'
};
static_assert(sizeof(FrameConstants) == 176);

// shaders/common/probe_blend.glsl's LocalProbe (std430).
struct GpuLocalProbe {
  glm::vec4 influenceMin;   // w: blend distance
  glm::vec4 influenceMax;   // w: priority
  glm::vec4 projectionMin;  // w: 1 box-projected
  glm::vec4 projectionMax;  // w: the cube of its live version
  glm::vec4 position;
};
static_assert(sizeof(GpuLocalProbe) == 80);

std::vector<GpuLocalProbe> packLocalProbes(const LocalProbes& local) {
  std::vector<GpuLocalProbe> packed;
  for (const LocalProbe& probe : local.probes) {
    const math::ProbeInfluence& influence = probe.influence;
    packed.push_back({glm::vec4(influence.boxMin, influence.blendDistance),
                      glm::vec4(influence.boxMax, influence.priority),
                      glm::vec4(probe.projectionMin, probe.boxProjection ? 1.0f : 0.0f),
                      glm::vec4(probe.projectionMax, float(probe.cube)), glm::vec4(probe.position, 0.0f)});
  }
  if (packed.empty()) packed.emplace_back();  // the buffer is bound either way
  return packed;
}

// Why the local probes cannot be drawn with; empty when they can.
std::string localProbesProblem(const LocalProbes& local, const graph::FrameGraph& graph) {
  if (local.probes.empty()) return {};
  if (local.probes.size() > LocalProbes::kMaxProbes)
    return std::to_string(local.probes.size()) + " local probes: at most " + std::to_string(LocalProbes::kMaxProbes);
  if (!local.specular.valid() || !local.irradiance.valid()) return "local probes without their cube arrays";
  const uint32_t cubes = std::min(graph.textureDesc(local.specular).layers, graph.textureDesc(local.irradiance).layers) / 6;
  for (const LocalProbe& probe : local.probes) {
    if (probe.cube >= cubes)
      return "local probe cube " + std::to_string(probe.cube) + " past the arrays' " + std::to_string(cubes);
    if (!(probe.influence.blendDistance >= 0.0f)) return "a local probe's blend distance is negative or NaN";
  }
  return {};
}

struct ForwardPush {
  uint32_t draw;
  uint32_t localProbes;  // DrawProbeList::packed
};

constexpr VkShaderStageFlags kGraphicsStages = VK_SHADER_STAGE_ALL_GRAPHICS;  // tessellation reads them too

// shaders/common/forward_shading.glsl's kFeatures bits.
constexpr uint32_t kLocalProbesFeature = 1, kPunctualLightsFeature = 2, kDiscLightsFeature = 4,
                   kDispersionFeature = 8, kIrradianceCubeFeature = 16, kMultiScatterFeature = 32,
                   kBoxProjectionFeature = 64, kDoubleSidedFeature = 128, kThinWalledFeature = 256;

}  // namespace

struct ForwardPass::Impl {
  vk::ContextState* state = nullptr;
  vk::DescriptorSetLayout setLayout;
  vk::PipelineLayout pipelineLayout;
  std::map<uint64_t, vk::Pipeline> pipelines;  // externally synchronized, as the Context
  vk::Sampler sampler;
  DefaultTextures defaults;  // for the slots a material leaves empty
};

ForwardPass::FrameVariant ForwardPass::frameVariant(const SceneView& scene, const ForwardSettings& settings,
                                                    bool localProbes) {
  uint32_t features = localProbes ? kLocalProbesFeature : 0;
  if (scene.lightCount > 0) features |= kPunctualLightsFeature | (scene.discLights ? kDiscLightsFeature : 0);
  if (settings.diffuse == DiffuseSource::IrradianceCube) features |= kIrradianceCubeFeature;
  if (settings.multiScatter) features |= kMultiScatterFeature;
  if (settings.boxProjection) features |= kBoxProjectionFeature;
  return {settings.samples == kMsaaSamples, features, settings.debugView,
          radianceTargetCode(settings.colorFormat).value_or(0)};
}

uint64_t ForwardPass::variantOf(const MaterialInfo& material, const FrameVariant& frame, uint32_t drawProbes) {
  const bool multisampled = frame.multisampled;
  const Shading shading = material.model == ShadingModel::Classic ? kClassic
                          : material.transmissive                 ? kTransmissive
                                                                  : kMetalRough;
  // shaders/forward.frag's kNormalDetail: none, tangent-space tilt, or the displaced facets.
  uint32_t detail = material.displacement == Displacement::Vertex ? 2u : material.surfaceDetail ? 1u : 0u;
  if (material.parallax != Parallax::None && material.displacement == Displacement::None)
    detail = 2u + uint32_t(material.parallax);  // 3 offset, 4 occlusion, 5 relief
  const uint32_t alpha = material.alphaMode == AlphaMode::Blend  ? kBlend
                         : material.alphaMode != AlphaMode::Mask ? kOpaque
                         : multisampled                          ? kAlphaToCoverage
                                                                 : kMask;
  uint32_t features = frame.features | (material.doubleSided ? kDoubleSidedFeature : 0);
  if (shading == kTransmissive) {
    if (material.dispersive) features |= kDispersionFeature;
    if (material.thinWalled) features |= kThinWalledFeature;
  }
  if (drawProbes == 0) features &= ~kLocalProbesFeature;  // the draw overlaps none: the global probe alone
  const uint32_t low = shading | uint32_t(material.displacement) << 2 | (multisampled ? 1u : 0u) << 4 |
                       detail << 5 | alpha << 8 | (material.surfaceTextures & 31u) << 10 |
                       (uint32_t(frame.debugView) & 7u) << 15 | (drawProbes & 7u) << 18 |
                       (frame.colorTarget & 3u) << 21;
  return uint64_t(low) | uint64_t(material.textures & 0xFFF) << 32 | uint64_t(features & 0xFFF) << 44;
}

size_t ForwardPass::pipelineCount() const { return impl_->pipelines.size(); }

Result<VkPipeline> ForwardPass::pipeline(uint64_t variant) const {
  if (const auto found = impl_->pipelines.find(variant); found != impl_->pipelines.end())
    return found->second.get();
  const uint32_t shading = variant & 3;
  const auto displacement = Displacement((variant >> 2) & 3);
  const bool multisampled = (variant >> 4) & 1;
  const uint32_t detail = (variant >> 5) & 7;
  const uint32_t alpha = (variant >> 8) & 3;
  const uint32_t surfaceTextures = (variant >> 10) & 31;
  const uint32_t debugView = (variant >> 15) & 7;
  const uint32_t drawProbes = (variant >> 18) & 7;
  const uint32_t colorTarget = (variant >> 21) & 3;
  const uint32_t textures = uint32_t(variant >> 32) & 0xFFF;
  const uint32_t features = uint32_t(variant >> 44) & 0xFFF;
  vk::GraphicsPipelineDesc desc;
  desc.vertexShader = displacement == Displacement::Vertex ? "forward_displaced.vert" : "forward.vert";
  if (displacement == Displacement::Tessellation) {
    desc.tessControlShader = "forward.tesc";
    desc.tessEvaluationShader = "forward.tese";
  }
  desc.fragmentShader = detail >= 3 ? "forward_parallax.frag" : "forward.frag";
  desc.fragmentConstants = {shading, detail, alpha, surfaceTextures, features, debugView, textures, drawProbes,
                            colorTarget};
  desc.alphaToCoverage = alpha == kAlphaToCoverage;
  desc.alphaBlend = alpha == kBlend;
  desc.samples = multisampled ? VkSampleCountFlagBits(kMsaaSamples) : VK_SAMPLE_COUNT_1_BIT;
  desc.colorFormats = {radianceTargetFormat(colorTarget)};
  desc.depthFormat = kDepthFormat;
  desc.depthTest = true;
  desc.depthWrite = alpha != kBlend;  // blended surfaces leave what is behind them visible
  desc.dynamicCullMode = true;
  desc.vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertexAttributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                           {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                           {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
                           {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
                           {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv1)}};
  const char* shadings[] = {"metal_rough", "transmissive", "classic"};
  const char* displacements[] = {"", ".tessellated", ".vertex_displaced"};
  const char* details[] = {"", ".normal_detail", ".facets", ".parallax", ".parallax_occlusion", ".relief"};
  const std::string name =
      std::string("forward.") + shadings[shading] + displacements[uint32_t(displacement)] + details[detail] +
      (alpha == kMask              ? ".alpha_mask"
       : alpha == kAlphaToCoverage ? ".alpha_to_coverage"
       : alpha == kBlend           ? ".alpha_blend"
                                   : "") +
      ((surfaceTextures & 1) ? ".procedural" : "") + ((surfaceTextures & 2) ? ".volume" : "") +
      ((surfaceTextures & 4) ? ".light_map" : "") + ((surfaceTextures & 8) ? ".specular_color_map" : "") +
      ((surfaceTextures & 16) ? ".transmission_maps" : "") + ((features & kDispersionFeature) ? ".dispersion" : "") +
      ((features & kLocalProbesFeature)
           ? (drawProbes == kSearchEveryProbe ? std::string(".local_probes_searched")
                                              : ".local_probes" + std::to_string(drawProbes))
           : std::string()) +
      ((features & kPunctualLightsFeature) ? ".lights" : "") +
      ((features & kDiscLightsFeature) ? ".disc_lights" : "") +
      ((features & kIrradianceCubeFeature) ? ".irradiance_cube" : ".sh9") +
      ((features & kMultiScatterFeature) ? ".multi_scatter" : "") +
      ((features & kBoxProjectionFeature) ? ".box_projected" : "") +
      ((features & kDoubleSidedFeature) ? ".double_sided" : "") + ((features & kThinWalledFeature) ? ".thin_walled" : "") +
      ".textures" + std::to_string(textures) +
      (debugView ? ".debug_view" + std::to_string(debugView) : "") +
      radianceTargetSuffix(colorTarget) + (multisampled ? ".msaa4" : "");
  PRISM_TRY_ASSIGN(vk::Pipeline created,
                   vk::createGraphicsPipeline(*impl_->state, impl_->pipelineLayout.get(), desc, name));
  const VkPipeline handle = created.get();
  impl_->pipelines.emplace(variant, std::move(created));
  return handle;
}

Result<ForwardPass> ForwardPass::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  ForwardPass pass;
  pass.impl_ = std::make_shared<Impl>();
  pass.impl_->state = &state;
  PRISM_TRY_ASSIGN(pass.impl_->defaults, DefaultTextures::create(state, "forward"));
  constexpr VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkDescriptorSetLayoutBinding bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kGraphicsStages, nullptr},             // frame
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},  // draw transforms
      {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_ALL_GRAPHICS,
       nullptr},                                                              // this draw's material
      {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, fragment, nullptr},           // lights
      {4, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, fragment, nullptr},           // SH9
      {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // specular chain
      {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // irradiance cube
      {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // BRDF LUT
      {8, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // base colour
      {9, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // metallic-roughness
      {10, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},  // occlusion
      {11, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},  // emissive
      {12, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},  // normal map
      {13, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_ALL_GRAPHICS,
       nullptr},                                                               // height map
      {14, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // specular map
      {15, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // light map
      {16, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // volume texture (3D)
      {17, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // specular colour map
      {18, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // transmission map
      {19, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // thickness map
      {20, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // local specular cube array
      {21, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},   // local irradiance cube array
      {22, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, fragment, nullptr}};          // local probe table
  PRISM_TRY_ASSIGN(pass.impl_->setLayout,
                   vk::createDescriptorSetLayout(state, bindings, "forward.set_layout", true));
  const VkDescriptorSetLayout setLayout = pass.impl_->setLayout.get();
  const VkPushConstantRange push{kGraphicsStages, 0, sizeof(ForwardPush)};
  PRISM_TRY_ASSIGN(pass.impl_->pipelineLayout,
                   vk::createPipelineLayout(state, {&setLayout, 1}, {&push, 1}, "forward.pipeline_layout"));
  PRISM_TRY_ASSIGN(pass.impl_->sampler, createLinearSampler(state, false, "forward.sampler"));
  return pass;
}

std::vector<uint32_t> ForwardPass::blendedBackToFront(const SceneView& scene, const glm::vec3& eye) {
  std::vector<uint32_t> blended;
  for (uint32_t i = 0; i < scene.draws.size(); ++i) {
    if (scene.info(scene.draws[i].material).alphaMode == AlphaMode::Blend) blended.push_back(i);
  }
  auto distance = [&](uint32_t draw) {
    const glm::vec3 d = scene.draws[draw].centre - eye;
    return glm::dot(d, d);
  };
  std::stable_sort(blended.begin(), blended.end(),
                   [&](uint32_t a, uint32_t b) { return distance(a) > distance(b); });
  return blended;
}

struct ForwardPass::Bindings {
  graph::Buffer frame, sh, localProbes;
  graph::Texture specular, irradiance, brdfLut;
  graph::Texture localSpecular, localIrradiance;  // invalid without local probes
  SceneBuffers scene;
};

ForwardPass::Bindings ForwardPass::readBindings(graph::Builder& b, graph::Buffer frame,
                                                graph::Buffer localProbes, const ProbeLighting& lighting,
                                                const SceneView& scene) const {
  Bindings bindings;
  bindings.scene = readSceneBuffers(b, scene, true);
  bindings.frame = b.read(frame, graph::Access::UniformGraphics);
  bindings.localProbes = b.read(localProbes, graph::Access::StorageBufferReadGraphics);
  if (!lighting.local.probes.empty()) {
    // Every cube of the arrays: one view serves every probe (the frame reads only the live ones).
    bindings.localSpecular = b.read(lighting.local.specular, graph::Access::SampledFragment);
    bindings.localIrradiance =
        b.read(lighting.local.irradiance, graph::Access::SampledFragment, graph::Subresource::mip(0));
  }
  bindings.sh = b.read(lighting.sh, graph::Access::UniformGraphics);
  bindings.specular = b.read(lighting.specular, graph::Access::SampledFragment);
  bindings.irradiance =
      b.read(lighting.irradiance, graph::Access::SampledFragment, graph::Subresource::mip(0));
  bindings.brdfLut = b.read(lighting.brdfLut, graph::Access::SampledFragment, graph::Subresource::mip(0));
  return bindings;
}

Status ForwardPass::prewarm(const SceneView& scene, const ForwardSettings& settings, bool localProbes) const {
  if (settings.samples != 1 && settings.samples != kMsaaSamples)
    return Error{"forward prewarm: " + std::to_string(settings.samples) + " samples: expected 1 or " +
                 std::to_string(kMsaaSamples)};
  const FrameVariant frame = frameVariant(scene, settings, localProbes);
  for (const MaterialInfo& info : scene.materialInfo) {
    PRISM_TRY(pipeline(variantOf(info, frame)));
    if (!localProbes) continue;
    // Which probes a draw lists depends on where the probes are: make every count.
    for (uint32_t count = 1; count <= kSearchEveryProbe; ++count) PRISM_TRY(pipeline(variantOf(info, frame, count)));
  }
  return {};
}

void ForwardPass::prepare(graph::Builder& b, const SceneView& scene, const ForwardSettings& settings,
                          const FrameVariant& frame, const std::vector<uint32_t>& draws,
                          const std::vector<DrawProbeList>& probes) const {
  if (settings.samples != 1 && settings.samples != kMsaaSamples)
    b.fail(std::to_string(settings.samples) + " samples: expected 1 or " + std::to_string(kMsaaSamples));
  if (!(settings.preExposure > 0.0f) || !std::isfinite(settings.preExposure))
    b.fail("preExposure " + std::to_string(settings.preExposure) + ": expected finite and above 0");
  for (size_t d = 0; d < draws.size(); ++d) {
    const MaterialInfo& info = scene.info(scene.draws[draws[d]].material);
    if (auto made = pipeline(variantOf(info, frame, probes[d].count)); !made) b.fail(made.error().message);
  }
}

void ForwardPass::record(graph::PassContext& pass, const Bindings& d, const SceneView& scene,
                         const std::vector<uint32_t>& draws, const std::vector<DrawProbeList>& probes,
                         const FrameVariant& frame, uint32_t width, uint32_t height) const {
  const vk::Dispatch& vk = impl_->state->vk;
  const VkCommandBuffer commands = pass.commands();
  const VkViewport viewport{0, 0, float(width), float(height), 0, 1};
  const VkRect2D scissor{{0, 0}, {width, height}};
  vk.vkCmdSetViewport(commands, 0, 1, &viewport);
  vk.vkCmdSetScissor(commands, 0, 1, &scissor);
  if (draws.empty()) return;
  const VkBuffer vertices = pass.buffer(d.scene.vertices);
  const VkDeviceSize offset = 0;
  vk.vkCmdBindVertexBuffers(commands, 0, 1, &vertices, &offset);
  vk.vkCmdBindIndexBuffer(commands, pass.buffer(d.scene.indices), 0, VK_INDEX_TYPE_UINT32);
  const VkSampler sampler = impl_->sampler.get();
  const VkImageView specular = pass.view(d.specular, {}, VK_IMAGE_VIEW_TYPE_CUBE);
  const VkImageView irradiance = pass.view(d.irradiance, graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_CUBE);
  const VkImageView lut = pass.view(d.brdfLut, graph::Subresource::mip(0));
  // Without local probes the global cubes stand in (as one-cube arrays) for the unused bindings.
  const bool local = d.localSpecular.valid();
  const VkImageView localSpecular =
      pass.view(local ? d.localSpecular : d.specular, {}, VK_IMAGE_VIEW_TYPE_CUBE_ARRAY);
  const VkImageView localIrradiance = pass.view(local ? d.localIrradiance : d.irradiance,
                                                graph::Subresource::mip(0), VK_IMAGE_VIEW_TYPE_CUBE_ARRAY);
  uint64_t bound = ~uint64_t(0);
  for (size_t n = 0; n < draws.size(); ++n) {
    const uint32_t i = draws[n];
    const Draw& draw = scene.draws[i];
    const MaterialInfo& info = scene.info(draw.material);
    if (const uint64_t variant = variantOf(info, frame, probes[n].count); variant != bound) {
      vk.vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipelines.at(variant).get());
      bound = variant;
    }
    vk.vkCmdSetCullMode(commands, info.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
    const MaterialTextures textures = impl_->defaults.fill(scene.textures(draw.material));
    vk::PushDescriptors()
        .uniformBuffer(0, pass.buffer(d.frame))
        .storageBuffer(1, pass.buffer(d.scene.drawTransforms))
        .uniformBuffer(2, pass.buffer(d.scene.materials), draw.material * scene.materialStride,
                       sizeof(GpuMaterial))
        .storageBuffer(3, pass.buffer(d.scene.lights))
        .uniformBuffer(4, pass.buffer(d.sh), 0, passes::IrradianceSh::kCoefficientBytes)
        .sampledImage(5, specular, sampler)
        .sampledImage(6, irradiance, sampler)
        .sampledImage(7, lut, sampler)
        .sampledImage(8, textures.baseColor, textures.baseColorSampler)
        .sampledImage(9, textures.metallicRoughness, textures.metallicRoughnessSampler)
        .sampledImage(10, textures.occlusion, textures.occlusionSampler)
        .sampledImage(11, textures.emissive, textures.emissiveSampler)
        .sampledImage(12, textures.normal, textures.normalSampler)
        .sampledImage(13, textures.height, textures.heightSampler)
        .sampledImage(14, textures.specular, textures.specularSampler)
        .sampledImage(15, textures.lightMap, textures.lightMapSampler)
        .sampledImage(16, textures.volume, textures.volumeSampler)
        .sampledImage(17, textures.specularColor, textures.specularColorSampler)
        .sampledImage(18, textures.transmission, textures.transmissionSampler)
        .sampledImage(19, textures.thickness, textures.thicknessSampler)
        .sampledImage(20, localSpecular, sampler)
        .sampledImage(21, localIrradiance, sampler)
        .storageBuffer(22, pass.buffer(d.localProbes))
        .push(*impl_->state, commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipelineLayout.get());
    const ForwardPush push{i, probes[n].packed};
    vk.vkCmdPushConstants(commands, impl_->pipelineLayout.get(), kGraphicsStages, 0, sizeof(push), &push);
    vk.vkCmdDrawIndexed(commands, draw.indexCount, 1, draw.firstIndex, 0, 0);
  }
}

ForwardPass::Targets ForwardPass::add(graph::FrameGraph& graph, const SceneView& scene,
                                      const ProbeLighting& lighting, const ForwardSettings& settings,
                                      uint32_t width, uint32_t height) const {
  const uint32_t samples = settings.samples == kMsaaSamples ? kMsaaSamples : 1;
  const graph::Texture color =
      graph.create("forward.color", graph::TextureDesc::multisampled2D(settings.colorFormat, width, height, samples));
  const graph::Texture depth =
      graph.create("forward.depth", graph::TextureDesc::multisampled2D(kDepthFormat, width, height, samples));
  return add(graph, scene, lighting, settings, color, depth);
}

ForwardPass::Targets ForwardPass::add(graph::FrameGraph& graph, const SceneView& scene,
                                      const ProbeLighting& lighting, const ForwardSettings& settings,
                                      graph::Texture color, graph::Texture depth) const {
  const graph::TextureDesc colorDesc = graph.textureDesc(color), depthDesc = graph.textureDesc(depth);
  const uint32_t width = colorDesc.width, height = colorDesc.height;
  FrameConstants constants{};
  constants.viewProjection = settings.camera.viewProjection();
  const uint32_t specularMips = graph.textureDesc(lighting.specular).mipLevels;
  constants.eye = glm::vec4(settings.camera.eye, float(specularMips - 1));
  constants.boxMin = glm::vec4(settings.boxMin, settings.boxProjection ? 1.0f : 0.0f);
  constants.boxMax = glm::vec4(settings.boxMax, 0.0f);
  constants.probe = glm::vec4(settings.probe, 0.0f);
  constants.options[0] = uint32_t(settings.diffuse);
  constants.options[1] = settings.multiScatter ? 1 : 0;
  constants.options[2] = scene.lightCount;
  const LocalProbes& local = lighting.local;
  constants.options[3] = uint32_t(local.probes.size());
  const float localLastMip = local.probes.empty() ? 0.0f : float(graph.textureDesc(local.specular).mipLevels - 1);
  constants.viewport = glm::vec4(float(width), float(height), localLastMip, 0.0f);
  constants.exposure = glm::vec4(settings.preExposure, 1.0f / lighting.scale, 1.0f / local.scale, 0.0f);
  std::string localProblem = localProbesProblem(local, graph);
  const auto badScale = [](float scale) { return !(scale > 0.0f) || !std::isfinite(scale); };
  if (badScale(lighting.scale) || badScale(local.scale))
    localProblem =
        "a probe's stored scale (ProbeLighting::scale, LocalProbes::scale) must be finite and above 0";
  const std::vector<GpuLocalProbe> localTable = localProblem.empty() ? packLocalProbes(local) : packLocalProbes({});

  impl_->defaults.addInitialization(graph);
  struct FrameData {
    graph::Buffer frame, localProbes;
  };
  const FrameData& frameData = graph.addPass<FrameData>(
      "forward.frame",
      [&](graph::Builder& b, FrameData& d) {
        if (!localProblem.empty()) b.fail(localProblem);
        d.frame =
            b.write(b.create("forward.frame", graph::BufferDesc{sizeof(FrameConstants)}), graph::Access::TransferDst);
        d.localProbes = b.write(
            b.create("forward.local_probes", graph::BufferDesc{localTable.size() * sizeof(GpuLocalProbe)}),
            graph::Access::TransferDst);
      },
      [this, constants, localTable](const FrameData& d, graph::PassContext& pass) {
        const vk::Dispatch& vk = impl_->state->vk;
        vk.vkCmdUpdateBuffer(pass.commands(), pass.buffer(d.frame), 0, sizeof(constants), &constants);
        vk.vkCmdUpdateBuffer(pass.commands(), pass.buffer(d.localProbes), 0,
                             localTable.size() * sizeof(GpuLocalProbe), localTable.data());
      });
  const graph::Buffer frame = frameData.frame;
  const graph::Buffer localProbes = frameData.localProbes;

  std::vector<uint32_t> surfaces;  // opaque and masked, in scene order
  for (uint32_t i = 0; i < scene.draws.size(); ++i) {
    if (scene.info(scene.draws[i].material).alphaMode != AlphaMode::Blend) surfaces.push_back(i);
  }
  const bool blendsLocal = !local.probes.empty() && localProblem.empty();
  FrameVariant frameFeatures = frameVariant(scene, settings, blendsLocal);
  frameFeatures.colorTarget = radianceTargetCode(colorDesc.format).value_or(0);
  const std::vector<DrawProbeList> surfaceProbes = listDrawProbes(scene, surfaces, local, blendsLocal);
  struct Data {
    Bindings bindings;
    graph::Texture color, depth;
  };
  const bool multisampled = settings.samples == kMsaaSamples;
  const Data& data = graph.addPass<Data>(
      "forward",
      [&](graph::Builder& b, Data& d) {
        if (width == 0 || height == 0 || width > 16384 || height > 16384)
          b.fail("target " + std::to_string(width) + "x" + std::to_string(height) +
                 ": expected 1 to 16384 a side");
        if (const std::string problem = radianceTargetProblem(colorDesc.format); !problem.empty()) b.fail(problem);
        if (depthDesc.format != kDepthFormat)
          b.fail("depth target " + vk::formatName(depthDesc.format) + ": expected " + vk::formatName(kDepthFormat));
        if (depthDesc.width != width || depthDesc.height != height || colorDesc.samples != depthDesc.samples ||
            colorDesc.samples != (multisampled ? kMsaaSamples : 1))
          b.fail("colour and depth targets differ in size or sample count, or from settings.samples");
        prepare(b, scene, settings, frameFeatures, surfaces, surfaceProbes);
        d.bindings = readBindings(b, frame, localProbes, lighting, scene);
        const glm::vec4 c = settings.clearColor.value_or(glm::vec4(0.0f));
        const graph::ColorAttachment target{
            settings.clearColor ? graph::AttachmentLoad::Clear : graph::AttachmentLoad::Discard,
            {{c.r, c.g, c.b, c.a}}};
        d.color = b.colorAttachment(color, target);
        d.depth = b.depthAttachment(depth, {settings.clearDepth ? graph::AttachmentLoad::Clear
                                                                : graph::AttachmentLoad::Preserve});
      },
      [this, scene, surfaces, surfaceProbes, width, height, frameFeatures](const Data& d, graph::PassContext& pass) {
        record(pass, d.bindings, scene, surfaces, surfaceProbes, frameFeatures, width, height);
      });
  return {data.color, data.depth, frame, localProbes};
}

ForwardPass::Targets ForwardPass::addBlended(graph::FrameGraph& graph, const SceneView& scene,
                                             const ProbeLighting& lighting, const ForwardSettings& settings,
                                             const Targets& targets, bool resolve) const {
  const std::vector<uint32_t> blended = blendedBackToFront(scene, settings.camera.eye);
  if (blended.empty()) return targets;
  struct Data {
    Bindings bindings;
    graph::Texture color, depth, resolved;
  };
  const graph::TextureDesc target = graph.textureDesc(targets.color);
  const bool multisampled = target.samples > 1;
  const bool blendsLocal = !lighting.local.probes.empty();
  FrameVariant frameFeatures = frameVariant(scene, settings, blendsLocal);
  frameFeatures.colorTarget = radianceTargetCode(target.format).value_or(0);
  const std::vector<DrawProbeList> blendedProbes = listDrawProbes(scene, blended, lighting.local, blendsLocal);
  const Data& data = graph.addPass<Data>(
      "forward.blended",
      [&](graph::Builder& b, Data& d) {
        prepare(b, scene, settings, frameFeatures, blended, blendedProbes);
        if (multisampled != (settings.samples == kMsaaSamples))
          b.fail("the targets' sample count differs from the settings'");
        d.bindings = readBindings(b, targets.frame, targets.localProbes, lighting, scene);
        d.color = b.colorAttachment(targets.color);
        d.depth = b.depthAttachment(targets.depth, {graph::AttachmentLoad::Preserve});
        if (multisampled && resolve) {
          d.resolved = b.resolveAttachment(
              d.color, b.create("forward.resolved",
                                graph::TextureDesc::image2D(target.format, target.width, target.height)));
        }
      },
      [this, scene, blended, blendedProbes, target, frameFeatures](const Data& d, graph::PassContext& pass) {
        record(pass, d.bindings, scene, blended, blendedProbes, frameFeatures, target.width, target.height);
      });
  return {data.resolved.valid() ? data.resolved : data.color, data.depth, targets.frame, targets.localProbes};
}

}  // namespace prism::passes
