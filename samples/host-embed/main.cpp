// host-embed: a minimal host engine with Prism inside. The host owns the instance, device,
// queue, command buffers and three frames in flight, with an offscreen colour and depth
// image per frame slot standing in for a swapchain. It loads a glTF into its own buffers
// (host_scene.cpp) and each frame has Prism capture that scene from a probe, prefilter
// it, forward-shade the host's meshes and tonemap into the host's colour image, all
// recorded into the host's command buffer; then the host draws its own HUD in a corner.
// The last frame goes to a PNG.
//
//   host-embed SCENE.gltf --out FILE.png [--frames N] [--size WxH] [--probe X,Y,Z] [--cube-size N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "host_device.hpp"
#include "host_scene.hpp"
#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/ibl/probe_passes.hpp"
#include "prism/image.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/forward.hpp"
#include "prism/passes/lit_view.hpp"
#include "prism/passes/skybox.hpp"
#include "prism/passes/tonemap.hpp"

namespace {

constexpr uint32_t kFramesInFlight = 3;
constexpr uint32_t kHudSize = 24;  // the host's own HUD square, at (kHudOffset, kHudOffset)
constexpr uint32_t kHudOffset = 4;

struct Options {
  std::string scene, out;
  uint32_t frames = 100, width = 320, height = 180, cubeSize = 32;
  glm::vec3 probe{0.0f, 0.5f, 0.0f};
};

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "host-embed: %s\n", message.c_str());
  std::exit(1);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    auto next = [&] {
      if (value == nullptr) fail(flag + " needs a value");
      ++i;
      return std::string(value);
    };
    if (flag == "--out") {
      o.out = next();
    } else if (flag == "--frames") {
      o.frames = uint32_t(std::strtoul(next().c_str(), nullptr, 10));
    } else if (flag == "--size") {
      if (std::sscanf(next().c_str(), "%ux%u", &o.width, &o.height) != 2) fail("--size: expected WxH");
    } else if (flag == "--probe") {
      if (std::sscanf(next().c_str(), "%f,%f,%f", &o.probe.x, &o.probe.y, &o.probe.z) != 3)
        fail("--probe: expected X,Y,Z");
    } else if (flag == "--cube-size") {
      o.cubeSize = uint32_t(std::strtoul(next().c_str(), nullptr, 10));
    } else if (o.scene.empty() && flag[0] != '-') {
      o.scene = flag;
    } else {
      fail("unknown argument " + flag);
    }
  }
  if (o.scene.empty() || o.out.empty() || o.frames < 1 || o.width < 2 * kHudSize || o.height < 2 * kHudSize)
    fail(
        "usage: host-embed SCENE.gltf --out FILE.png [--frames N] [--size WxH] [--probe X,Y,Z] [--cube-size "
        "N]");
  return o;
}

template <typename T>
T require(prism::Result<T> result) {
  if (!result) fail(result.error().message);
  return std::move(result).value();
}

void require(const prism::Status& status) {
  if (!status) fail(status.error().message);
}

// What the host keeps per frame slot.
struct FrameSlot {
  VkCommandBuffer commands = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;
  uint64_t frame = 0;  // the frame it last ran (0: none)
  HostImage color, depth;
};

// Prism's passes, made once.
struct Passes {
  prism::passes::CubemapCapture capture;
  prism::ibl::ProbePasses probe;
  prism::passes::ForwardPass forward;
  prism::passes::Skybox skybox;
  prism::passes::TonemapPass tonemap;
};

// One frame of Prism inside the host's frame: capture, prefilter, forward, skybox,
// tonemap into the host's colour image, which enters and leaves in the host's states.
// README: begin embedding-frame
void addPrismFrame(prism::graph::FrameGraph& graph, const Passes& passes, const HostScene& scene,
                   const FrameSlot& slot, const Options& o) {
  using namespace prism;
  using graph::TextureDesc;
  passes::CaptureSettings capture;
  capture.probe = o.probe;
  const graph::Texture cube = passes.capture.add(
      graph, scene.view(), capture,
      graph.create("host.environment", TextureDesc::cube(graph::kRadianceFormat, o.cubeSize,
                                                         TextureDesc::fullMipCount(o.cubeSize))));
  const ibl::ProbeResults probe = passes.probe.add(graph, cube, {});

  // The host's depth image: whatever the previous frame left, discarded (cleared).
  graph::ImportedTexture depth;
  depth.image = slot.depth.image;
  depth.desc = TextureDesc::image2D(passes::ForwardPass::kDepthFormat, o.width, o.height);
  depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  depth.entry = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
  depth.hasExit = true;
  depth.exit = {VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
  // The host's colour image rests in TRANSFER_SRC between frames (it reads frames back);
  // Prism leaves it ready for the host's HUD copy.
  graph::ImportedTexture color;
  color.image = slot.color.image;
  color.desc = TextureDesc::image2D(passes::TonemapPass::kDisplayFormat, o.width, o.height);
  color.usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  color.entry = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
  color.hasExit = true;
  color.exit = {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT};
  // The lit view: forward, the sky, alpha-blended draws over it, the tonemap.
  passes::LitViewSettings view;
  view.forward.camera = scene.camera(float(o.width) / float(o.height));
  view.forward.probe = o.probe;
  passes::addLitView(graph, {passes.forward, passes.skybox, passes.tonemap}, scene.view(), probe.lighting, view,
                     graph.importTexture("host.color", color), graph.importTexture("host.depth", depth));
}
// README: end embedding-frame

// Everything of Prism's lives in here, so it is gone before the host destroys its device.
bool run(HostDevice& device, const Options& o) {
  // Prism on the host's device, allocating through the host's callbacks (counted).
  AllocationCounter counter;
  const VkAllocationCallbacks callbacks = counter.callbacks();
  prism::HostContextInfo info;
  info.instance = device.instance;
  info.physicalDevice = device.physicalDevice;
  info.device = device.device;
  info.queueFamilyIndex = device.queueFamily;
  info.getInstanceProcAddr = vkGetInstanceProcAddr;
  info.allocationCallbacks = &callbacks;
  info.debugUtilsEnabled = true;
  info.enabledFeatureChain = &device.enabledFeatures;  // what vkCreateDevice was given
  info.enabledExtensions = device.enabledExtensions;
  prism::Context context = require(prism::Context::createFromHost(info));

  HostScene scene;
  if (const std::string problem = scene.load(device, o.scene); !problem.empty()) fail(problem);
  const Passes passes{
      require(prism::passes::CubemapCapture::create(context)),
      require(prism::ibl::ProbePasses::create(context)), require(prism::passes::ForwardPass::create(context)),
      require(prism::passes::Skybox::create(context)), require(prism::passes::TonemapPass::create(context))};
  // Every pipeline the scene needs, before the first frame (no first-use hitch).
  require(passes.forward.prewarm(scene.view()));
  prism::graph::GraphResources resources(context);

  // The host's frame slots and its HUD: a small gradient it copies into a corner.
  std::vector<FrameSlot> slots(kFramesInFlight);
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = device.commandPool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  for (FrameSlot& slot : slots) {
    check(vkAllocateCommandBuffers(device.device, &allocate, &slot.commands), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device.device, &fence, nullptr, &slot.done), "vkCreateFence");
    slot.color = createImage(device, VK_IMAGE_TYPE_2D, prism::passes::TonemapPass::kDisplayFormat,
                             {o.width, o.height, 1},
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_VIEW_TYPE_2D, VK_IMAGE_ASPECT_COLOR_BIT);
    slot.depth = createImage(device, VK_IMAGE_TYPE_2D, prism::passes::ForwardPass::kDepthFormat,
                             {o.width, o.height, 1}, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                             VK_IMAGE_VIEW_TYPE_2D, VK_IMAGE_ASPECT_DEPTH_BIT);
  }
  HostBuffer hud = createBuffer(device, kHudSize * kHudSize * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  for (uint32_t y = 0; y < kHudSize; ++y) {
    for (uint32_t x = 0; x < kHudSize; ++x) {
      auto* texel = static_cast<uint8_t*>(hud.mapped) + (y * kHudSize + x) * 4;
      texel[0] = uint8_t(255 * x / kHudSize), texel[1] = 255, texel[2] = uint8_t(255 * y / kHudSize),
      texel[3] = 255;
    }
  }
  HostBuffer readback =
      createBuffer(device, VkDeviceSize(o.width) * o.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

  uint64_t completed = 0;  // newest frame whose fence signalled
  uint64_t allocationsAfterWarmUp = 0, bytesAfterWarmUp = 0;
  prism::graph::GraphResourceStats statsAfterWarmUp;
  size_t pipelinesAfterWarmUp = 0;
  // README: begin embedding-loop
  for (uint64_t frame = 1; frame <= o.frames; ++frame) {
    FrameSlot& slot = slots[frame % kFramesInFlight];
    if (slot.frame != 0) {  // the slot's previous frame must be done before it is reused
      check(vkWaitForFences(device.device, 1, &slot.done, VK_TRUE, UINT64_MAX), "vkWaitForFences");
      check(vkResetFences(device.device, 1, &slot.done), "vkResetFences");
      completed = std::max(completed, slot.frame);
    }
    slot.frame = frame;
    require(resources.beginFrame(frame, completed));

    prism::graph::FrameGraph graph;
    addPrismFrame(graph, passes, scene, slot, o);
    require(graph.compile(resources));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    check(vkBeginCommandBuffer(slot.commands, &begin), "vkBeginCommandBuffer");
    // On an error the command buffer is half recorded: the host would reset it, not submit.
    require(graph.execute(resources, slot.commands));
    // README: end embedding-loop

    // The host's own drawing after Prism's: the HUD copy, then the image rests readable.
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageOffset = {int32_t(kHudOffset), int32_t(kHudOffset), 0};
    region.imageExtent = {kHudSize, kHudSize, 1};
    vkCmdCopyBufferToImage(slot.commands, hud.buffer, slot.color.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    imageBarrier(slot.commands, slot.color.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    if (frame == o.frames) {
      VkBufferImageCopy whole{};
      whole.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      whole.imageExtent = {o.width, o.height, 1};
      vkCmdCopyImageToBuffer(slot.commands, slot.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             readback.buffer, 1, &whole);
    }
    check(vkEndCommandBuffer(slot.commands), "vkEndCommandBuffer");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &slot.commands;
    check(vkQueueSubmit(device.queue, 1, &submit, slot.done), "vkQueueSubmit");

    if (frame == 3) {  // from here on Prism must create nothing
      allocationsAfterWarmUp = counter.allocations;
      bytesAfterWarmUp = context.deviceBytesReserved();
      statsAfterWarmUp = resources.stats();
      pipelinesAfterWarmUp = passes.forward.pipelineCount();
    }
  }
  check(vkDeviceWaitIdle(device.device), "vkDeviceWaitIdle");

  const prism::graph::GraphResourceStats stats = resources.stats();
  const uint64_t newObjects = (stats.imagesCreated - statsAfterWarmUp.imagesCreated) +
                              (stats.imageViewsCreated - statsAfterWarmUp.imageViewsCreated) +
                              (stats.buffersCreated - statsAfterWarmUp.buffersCreated) +
                              (stats.heapsAllocated - statsAfterWarmUp.heapsAllocated) +
                              (passes.forward.pipelineCount() - pipelinesAfterWarmUp);
  const uint64_t newAllocations = counter.allocations - allocationsAfterWarmUp;
  const uint64_t newBytes = context.deviceBytesReserved() - bytesAfterWarmUp;
  std::fprintf(
      stderr,
      "host-embed: %u frames, %u in flight; after frame 3 Prism created %llu objects, made %llu host "
      "allocations through the host's callbacks and reserved %llu more bytes of device memory; "
      "%u validation messages\n",
      o.frames, kFramesInFlight, (unsigned long long)newObjects, (unsigned long long)newAllocations,
      (unsigned long long)newBytes, device.validationMessages.load());

  // The last frame as a PNG: the image holds sRGB bytes, writePng takes linear values.
  prism::ImageRgba32f image = prism::ImageRgba32f::filled(o.width, o.height, 0, 0, 0, 1);
  const auto* bytes = static_cast<const uint8_t*>(readback.mapped);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float encoded = float(bytes[i]) / 255.0f;
    image.pixels[i] = i % 4 == 3 ? encoded : prism::srgbToLinear(encoded);
  }
  const prism::Status written = prism::writePng(o.out, image);

  destroyBuffer(device, hud);
  destroyBuffer(device, readback);
  for (FrameSlot& slot : slots) {
    vkDestroyFence(device.device, slot.done, nullptr);
    destroyImage(device, slot.color);
    destroyImage(device, slot.depth);
  }
  scene.destroy(device);
  require(written);
  return newObjects == 0 && newAllocations == 0 && newBytes == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  HostDevice device;
  if (const std::string problem = device.create(); !problem.empty()) fail(problem);
  const bool steady = run(device, o);
  device.destroy();  // the messenger sees Prism's objects destroyed too
  const uint32_t messages = device.validationMessages;
  if (messages > 0) std::fprintf(stderr, "host-embed: %u validation messages\n", messages);
  return steady && messages == 0 ? 0 : 1;
}
