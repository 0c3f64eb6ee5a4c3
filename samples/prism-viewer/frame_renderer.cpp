#include "frame_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "prism/passes/lit_view.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/try.hpp"

namespace {

using namespace prism;
using graph::TextureDesc;

// The global probe's results, kept across frames.
constexpr const char* kSpecular = "viewer.probe.specular";
constexpr const char* kIrradiance = "viewer.probe.irradiance";
constexpr const char* kBrdfLut = "viewer.probe.brdf_lut";
constexpr ResourceState kShWritten{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};

// Orders the transfers after it behind the transfer writes before it (a clear, then
// copies or a blit into the same image within one pass).
void transferWritesDone(VkCommandBuffer commands) {
  VkMemoryBarrier2 done{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  done.srcStageMask = done.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  done.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  done.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &done;
  vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace

ImageRgba32f rotateEquirect(const ImageRgba32f& equirect, float degrees) {
  if (std::fmod(degrees, 360.0f) == 0.0f) return equirect;
  ImageRgba32f rotated = equirect;
  const float shift = degrees / 360.0f * float(equirect.width);
  const auto wrap = [w = int64_t(equirect.width)](float column) {
    return size_t(((int64_t(column) % w) + w) % w);
  };
  for (uint32_t y = 0; y < equirect.height; ++y) {
    for (uint32_t x = 0; x < equirect.width; ++x) {
      const float from = float(x) + shift;
      const float floor = std::floor(from), t = from - floor;
      const size_t a = (size_t(y) * equirect.width + wrap(floor)) * 4;
      const size_t b = (size_t(y) * equirect.width + wrap(floor + 1.0f)) * 4;
      for (size_t c = 0; c < 4; ++c)
        rotated.pixels[(size_t(y) * equirect.width + x) * 4 + c] =
            equirect.pixels[a + c] * (1.0f - t) + equirect.pixels[b + c] * t;
    }
  }
  return rotated;
}

Result<std::unique_ptr<FrameRenderer>> FrameRenderer::create(Context& context, const WindowDevice& device,
                                                             uint32_t cubeSize) {
  std::unique_ptr<FrameRenderer> made(new FrameRenderer(device));
  FrameRenderer& renderer = *made;
  renderer.context_ = &context;
  renderer.cubeSize_ = cubeSize;
  PRISM_TRY_ASSIGN(renderer.probe_, ibl::ProbePasses::create(context));
  PRISM_TRY_ASSIGN(renderer.capture_, passes::CubemapCapture::create(context));
  PRISM_TRY_ASSIGN(renderer.toCube_, passes::EnvironmentToCube::create(context));
  PRISM_TRY_ASSIGN(renderer.mips_, passes::MipChain::create(context));
  PRISM_TRY_ASSIGN(renderer.forward_, passes::ForwardPass::create(context));
  PRISM_TRY_ASSIGN(renderer.skybox_, passes::Skybox::create(context));
  PRISM_TRY_ASSIGN(renderer.tonemap_, passes::TonemapPass::create(context));
  Result<scene::GpuScene> room = Error{"not recorded"};
  const scene::Scene defaultRoom = scene::defaultScene();
  renderer.roomProbe_ = defaultRoom.probe;
  submitAndWait(device, [&](VkCommandBuffer commands) { room = scene::GpuScene::record(context, defaultRoom, commands); });
  if (!room) return Error{"the default room: " + room.error().message};
  room->releaseStaging();
  renderer.room_ = std::move(*room);
  renderer.sh_ = createMappedBuffer(device, ibl::ProbeTargets::kShBytes,
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                    "viewer.probe.sh9");
  return made;
}

FrameRenderer::~FrameRenderer() { destroyBuffer(*device_, sh_); }

Status FrameRenderer::setEnvironment(std::optional<ImageRgba32f> equirect, float rotationDegrees) {
  source_ = std::move(equirect);
  uploaded_.reset();
  bake_ = true;
  storage_ = {};
  if (!source_) return {};
  const ImageRgba32f rotated = rotateEquirect(*source_, rotationDegrees);
  // A half probe, pre-exposed down where a sun left in would pass half's range.
  PRISM_TRY_ASSIGN(storage_, ibl::fitCubeStorage(rotated, {}, "the environment", ibl::Overrange::Rescale));
  const TextureDesc desc = TextureDesc::image2D(graph::kRadianceFormat, rotated.width, rotated.height,
                                                TextureDesc::fullMipCount(std::max(rotated.width, rotated.height)));
  Result<graph::UploadedTexture> uploaded = Error{"not recorded"};
  submitAndWait(*device_, [&](VkCommandBuffer commands) {
    uploaded = graph::UploadedTexture::record(*context_, desc, {&rotated, 1}, commands, "viewer.environment_image");
  });
  if (!uploaded) return uploaded.error();
  uploaded->releaseStaging();
  uploaded_ = std::move(*uploaded);
  return {};
}

passes::ProbeLighting FrameRenderer::globalProbe(graph::FrameGraph& graph) {
  const uint32_t mips = TextureDesc::fullMipCount(cubeSize_);
  ibl::ProbeSettings settings;
  settings.storage = storage_;
  graph::ImportedBuffer sh;
  sh.buffer = sh_.buffer;
  sh.desc = {ibl::ProbeTargets::kShBytes};
  sh.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
  sh.entry = kShWritten;
  ibl::ProbeTargets targets;
  targets.specular = graph.persistent(kSpecular, TextureDesc::cube(storage_.format, cubeSize_, mips));
  targets.irradiance =
      graph.persistent(kIrradiance, TextureDesc::cube(storage_.format, settings.irradianceSize));
  targets.brdfLut = graph.persistent(
      kBrdfLut, TextureDesc::image2D(ibl::ProbeTargets::kLutFormat, settings.lutSize, settings.lutSize));
  targets.sh = graph.importBuffer("viewer.probe.sh9", sh);
  if (!bake_) return {targets.specular, targets.irradiance, storage_.scale, targets.sh, targets.brdfLut, {}};
  bake_ = false;
  // As prism-render: the equirect through its mip chain into a cube, or a capture of the room.
  const TextureDesc cubeDesc = TextureDesc::cube(graph::kRadianceFormat, cubeSize_, mips);
  graph::Texture cube;
  if (uploaded_) {
    const graph::Texture image = mips_.add(graph, graph.importTexture("viewer.environment_image", uploaded_->import()));
    cube = toCube_.add(graph, image, passes::EnvironmentLayout::Equirect, graph.create("viewer.environment", cubeDesc));
  } else {
    passes::CaptureSettings capture;
    capture.probe = roomProbe_;
    cube = capture_.add(graph, room_->view(), capture, graph.create("viewer.environment", cubeDesc));
  }
  return probe_.add(graph, cube, settings, targets).lighting;
}

graph::Texture FrameRenderer::cross(graph::FrameGraph& graph, graph::Texture cube, uint32_t level) const {
  const TextureDesc desc = graph.textureDesc(cube);
  level = std::min(level, desc.mipLevels - 1);
  const uint32_t face = std::max(1u, desc.width >> level);
  struct Cross {
    graph::Texture cube, cross;
    uint32_t level, face;
  };
  // The horizontal cross, as prism-bake's preview: -X, +Z, +X, -Z across, +Y above +Z,
  // -Y below it; the other six cells stay black.
  return graph
      .addPass<Cross>(
          "viewer.cross",
          [&](graph::Builder& b, Cross& d) {
            d.level = level, d.face = face;
            d.cube = b.read(cube, Access::TransferSrc, graph::Subresource{level, 1, 0, 6});
            d.cross = b.write(b.create("viewer.cross", TextureDesc::image2D(desc.format, 4 * face, 3 * face)),
                              Access::TransferDst);
          },
          [](const Cross& d, graph::PassContext& pass) {
            const VkClearColorValue black{};
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(pass.commands(), pass.image(d.cross), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1,
                                 &range);
            transferWritesDone(pass.commands());
            const int32_t cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};  // +X -X +Y -Y +Z -Z
            VkImageCopy regions[6]{};
            for (uint32_t f = 0; f < 6; ++f) {
              regions[f].srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, d.level, f, 1};
              regions[f].dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
              regions[f].dstOffset = {cells[f][0] * int32_t(d.face), cells[f][1] * int32_t(d.face), 0};
              regions[f].extent = {d.face, d.face, 1};
            }
            vkCmdCopyImage(pass.commands(), pass.image(d.cube), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           pass.image(d.cross), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 6, regions);
          })
      .cross;
}

graph::Texture FrameRenderer::add(graph::FrameGraph& graph, const SceneView& scene, const passes::LocalProbes& local,
                                  const math::ViewCamera& camera, const glm::vec3& probe, const ViewSettings& settings,
                                  const FrameTarget& target) {
  passes::ProbeLighting lighting = globalProbe(graph);
  if (settings.localProbes) lighting.local = local;
  passes::TonemapSettings tonemap = settings.tonemap;
  const auto displayOf = [&](uint32_t width, uint32_t height) {
    return graph.create("viewer.display", TextureDesc::image2D(passes::TonemapPass::kDisplayFormat, width, height));
  };
  graph::Texture display;
  if (settings.mode == ViewMode::Shaded) {
    passes::ForwardSettings forward;
    forward.camera = camera;
    forward.diffuse = settings.diffuse;
    forward.multiScatter = settings.multiScatter;
    forward.probe = probe;
    forward.debugView = settings.debugView;
    if (settings.debugView != passes::ForwardDebugView::None) tonemap = {0.0f, math::Tonemap::None};  // values as they are
    display = passes::addLitView(graph, {forward_, skybox_, tonemap_}, scene, lighting,
                                 {forward, settings.skyboxLevel, sun_, tonemap},
                                 displayOf(target.extent.width, target.extent.height));
  } else {
    const graph::Texture hdr =
        cross(graph, settings.mode == ViewMode::SpecularCross ? lighting.specular : lighting.irradiance,
              settings.mode == ViewMode::SpecularCross ? settings.crossLevel : 0);
    tonemap.exposure -= std::log2(lighting.scale);  // the texels as stored: radiance x the probe's scale
    const TextureDesc hdrDesc = graph.textureDesc(hdr);
    display = tonemap_.add(graph, hdr, displayOf(hdrDesc.width, hdrDesc.height), tonemap);
  }

  // The swapchain image: whatever it held is discarded; it leaves ready to present.
  graph::ImportedTexture swapchain;
  swapchain.image = target.image;
  swapchain.desc = TextureDesc::image2D(target.format, target.extent.width, target.extent.height);
  swapchain.usage = target.usage;
  swapchain.entry = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE};
  swapchain.hasExit = true;
  swapchain.exit = {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE};
  struct Present {
    graph::Texture display, swapchain;
  };
  // The display image is RGBA, lavapipe's swapchains BGRA: a blit converts (and, for the
  // crosses, fits the picture into the window, the rest cleared).
  return graph
      .addPass<Present>(
          "viewer.present",
          [&](graph::Builder& b, Present& d) {
            d.display = b.read(display, Access::TransferSrc);
            d.swapchain = b.write(graph.importTexture("viewer.swapchain", swapchain), Access::TransferDst);
          },
          [](const Present& d, graph::PassContext& pass) {
            const TextureDesc& from = pass.desc(d.display);
            const TextureDesc& to = pass.desc(d.swapchain);
            const float scale = std::min(float(to.width) / float(from.width), float(to.height) / float(from.height));
            const int32_t width = std::max(1, int32_t(float(from.width) * scale));
            const int32_t height = std::max(1, int32_t(float(from.height) * scale));
            const int32_t x = (int32_t(to.width) - width) / 2, y = (int32_t(to.height) - height) / 2;
            const bool fills = width == int32_t(to.width) && height == int32_t(to.height);
            if (!fills) {
              const VkClearColorValue grey{{0.02f, 0.02f, 0.02f, 1.0f}};
              const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
              vkCmdClearColorImage(pass.commands(), pass.image(d.swapchain), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   &grey, 1, &range);
              transferWritesDone(pass.commands());
            }
            VkImageBlit blit{};
            blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            blit.srcOffsets[1] = {int32_t(from.width), int32_t(from.height), 1};
            blit.dstOffsets[0] = {x, y, 0};
            blit.dstOffsets[1] = {x + width, y + height, 1};
            vkCmdBlitImage(pass.commands(), pass.image(d.display), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           pass.image(d.swapchain), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                           fills ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
          })
      .swapchain;
}
