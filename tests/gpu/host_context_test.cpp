// A host engine's view: the test creates its own instance, device, queue and command
// buffer, hands them to Prism, lets Prism record, and submits itself.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gpu_fixture.hpp"
#include "host_engine.hpp"

#include <algorithm>

#include "passes/fill_pattern.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/graph/uploaded_texture.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/environment_to_cube.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"
#include "vk/dispatch.hpp"
#include "vk/validation_messenger.hpp"

namespace prism {
namespace {

using test::HostEngine;

TEST_F(HostEngine, PrismRecordsIntoTheHostsCommandBuffer) {
  auto context = Context::createFromHost(hostInfo());
  ASSERT_TRUE(context.ok()) << context.error().message;
  EXPECT_FALSE(context->headless());
  EXPECT_EQ(context->device(), device_);
  vk::ContextState& state = vk::stateOf(*context);

  constexpr uint32_t kSize = 16, kSeed = 7;
  vk::ImageDesc desc;
  desc.format = VK_FORMAT_R32G32B32A32_UINT;
  desc.extent = {kSize, kSize, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state, desc, "host_test.pattern");
  ASSERT_TRUE(image.ok()) << image.error().message;
  auto view = vk::createImageView(state, *image, "host_test.pattern.view");
  ASSERT_TRUE(view.ok());
  auto readback = vk::createBuffer(
      state, {kSize * kSize * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
      "host_test.readback");
  ASSERT_TRUE(readback.ok()) << readback.error().message;
  auto fill = passes::FillPattern::create(state);
  ASSERT_TRUE(fill.ok()) << fill.error().message;

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vk_.vkBeginCommandBuffer(commands_, &begin), VK_SUCCESS);
  const ResourceState storage{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
  const ResourceState copySource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_TRANSFER_READ_BIT};
  vk::imageBarrier(state, commands_, image->get(), vk::wholeRange(*image), {}, storage);
  fill->record(commands_, view->get(), {kSize, kSize}, kSeed);
  vk::imageBarrier(state, commands_, image->get(), vk::wholeRange(*image), storage, copySource);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {kSize, kSize, 1};
  vk_.vkCmdCopyImageToBuffer(commands_, image->get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback->get(),
                             1, &region);
  vk::transferToHostBarrier(state, commands_);
  ASSERT_EQ(vk_.vkEndCommandBuffer(commands_), VK_SUCCESS);
  submitAndWait();

  const auto* words = reinterpret_cast<const uint32_t*>(readback->mapped());
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const auto want = passes::fillPatternTexel(x, y, kSeed);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(words[(y * kSize + x) * 4 + c], want[c]) << x << "," << y;
    }
  }
}

TEST_F(HostEngine, HostContextNeverSubmits) {
  auto context = Context::createFromHost(hostInfo());
  ASSERT_TRUE(context.ok()) << context.error().message;
  const Status status = vk::submitOneShot(vk::stateOf(*context), "host_test.submit", [](VkCommandBuffer) {});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("headless"), std::string::npos) << status.error().message;
}

// Issue 30: a feature the host left out gave 24 validation errors and then a pipeline
// failure naming no cause. Given what the host enabled, createFromHost names it and why.
TEST_F(HostEngine, AFeatureOrExtensionTheHostLeftOutIsNamed) {
  VkPhysicalDeviceVulkan13Features v13 = v13_;
  VkPhysicalDeviceVulkan12Features v12 = v12_;
  VkPhysicalDeviceVulkan11Features v11 = v11_;
  VkPhysicalDeviceFeatures2 features = features_;
  v12.pNext = &v13;
  v11.pNext = &v12;
  features.pNext = &v11;
  features.features.tessellationShader = VK_FALSE;
  v11.multiview = VK_FALSE;
  HostContextInfo info = hostInfo();
  info.enabledFeatureChain = &features;
  auto context = Context::createFromHost(info);
  ASSERT_FALSE(context.ok());
  const std::string& message = context.error().message;
  EXPECT_NE(message.find("the device was created without features Prism needs"), std::string::npos)
      << message;
  EXPECT_NE(message.find("multiview (the cube capture draws six faces in one pass)"), std::string::npos)
      << message;
  EXPECT_NE(message.find("tessellationShader (tessellated displacement mapping)"), std::string::npos)
      << message;

  info = hostInfo();
  info.enabledExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  context = Context::createFromHost(info);
  ASSERT_FALSE(context.ok());
  EXPECT_NE(context.error().message.find("without the extension VK_KHR_push_descriptor"), std::string::npos)
      << context.error().message;

  // What enableFeatures sets is exactly what Prism checks for, and each has a reason.
  EXPECT_TRUE(Context::createFromHost(hostInfo()).ok());
  EXPECT_EQ(DeviceRequirements::features().size(), 10u);
  for (const DeviceRequirements::Feature& feature : DeviceRequirements::features())
    EXPECT_GT(std::string(feature.why).size(), 10u) << feature.name;
}

TEST_F(HostEngine, RejectsIncompleteOrOldHandles) {
  HostContextInfo missing = hostInfo();
  missing.device = VK_NULL_HANDLE;
  EXPECT_FALSE(Context::createFromHost(missing).ok());
  HostContextInfo old = hostInfo();
  old.apiVersion = VK_API_VERSION_1_2;
  const auto result = Context::createFromHost(old);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("1.3"), std::string::npos) << result.error().message;
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

// A pass that copies mip 0 of the cube's +X face (size x size) into `readback`, which it
// leaves for the host to read.
void addFaceReadback(graph::FrameGraph& graph, const vk::Dispatch& vk, graph::Texture cube,
                     const vk::Buffer& readback, uint32_t size) {
  struct Copy {
    graph::Texture cube;
    graph::Buffer out;
  };
  graph.addPass<Copy>(
      "copy",
      [&](graph::Builder& b, Copy& d) {
        d.cube = b.read(cube, Access::TransferSrc, graph::Subresource::mipLayer(0, 0));
        graph::ImportedBuffer out;
        out.buffer = readback.get();
        out.desc = {readback.size()};
        out.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        out.hasExit = true;
        out.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        d.out = b.write(b.importBuffer("readback", out), Access::TransferDst);
      },
      [&vk, size](const Copy& d, graph::PassContext& pass) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {size, size, 1};
        vk.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.cube), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                  pass.buffer(d.out), 1, &region);
      });
}

// Uploads on a host context are recorded into the host's command buffer, never submitted:
// here the default room is recorded, then captured by a graph in the same command buffer
// (its buffers' bufferState orders the capture after the copies), and the +X face read
// back by the host.
TEST_F(HostEngine, SceneUploadsAreRecordedIntoTheHostsCommandBuffer) {
  auto context = Context::createFromHost(hostInfo());
  ASSERT_TRUE(context.ok()) << context.error().message;
  const scene::Scene room = scene::defaultScene();
  const auto refused = scene::GpuScene::upload(*context, room);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("GpuScene::record"), std::string::npos) << refused.error().message;

  vk::ContextState& state = vk::stateOf(*context);
  auto capture = passes::CubemapCapture::create(*context);
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  constexpr uint32_t kSize = 16;
  auto readback = vk::createBuffer(
      state, {kSize * kSize * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
      "host.readback");
  ASSERT_TRUE(readback.ok()) << readback.error().message;
  graph::GraphResources resources(*context);

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vk_.vkBeginCommandBuffer(commands_, &begin), VK_SUCCESS);
  auto gpu = scene::GpuScene::record(*context, room, commands_);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  graph::FrameGraph graph;
  const graph::Texture cube =
      capture->add(graph, gpu->view(), {},
                   graph.create("cube", graph::TextureDesc::cube(graph::kRadianceFormat, kSize)));
  addFaceReadback(graph, vk_, cube, *readback, kSize);
  ASSERT_TRUE(graph.compile(resources).ok());
  ASSERT_TRUE(graph.execute(resources, commands_).ok());
  ASSERT_EQ(vk_.vkEndCommandBuffer(commands_), VK_SUCCESS);
  submitAndWait();
  gpu->releaseStaging();  // the host knows the upload's submission completed

  const auto* texels = reinterpret_cast<const float*>(readback->mapped());
  const size_t centre = (kSize / 2 * kSize + kSize / 2) * 4;
  const glm::vec3 wall(texels[centre], texels[centre + 1], texels[centre + 2]);
  EXPECT_GT(wall.r, 3.0f * std::max(wall.g, wall.b)) << "+X is the red wall: " << wall.r << " " << wall.g;
  EXPECT_TRUE(gpu->view().bufferState == ResourceState{}) << "nothing pending once released";
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

// An environment image uploaded for a host: recorded into its command buffer with the
// graph that turns it into a cube (its mips, then the cube), submitted by the host.
TEST_F(HostEngine, EnvironmentUploadsAreRecordedIntoTheHostsCommandBuffer) {
  auto context = Context::createFromHost(hostInfo());
  ASSERT_TRUE(context.ok()) << context.error().message;
  vk::ContextState& state = vk::stateOf(*context);
  auto mips = passes::MipChain::create(*context);
  auto toCube = passes::EnvironmentToCube::create(*context);
  ASSERT_TRUE(mips.ok() && toCube.ok());
  constexpr uint32_t kSize = 8;
  auto readback = vk::createBuffer(
      state, {kSize * kSize * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
      "host.readback");
  ASSERT_TRUE(readback.ok()) << readback.error().message;
  graph::GraphResources resources(*context);

  const ImageRgba32f sky = ImageRgba32f::filled(16, 8, 0.25f, 0.5f, 0.75f, 1.0f);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vk_.vkBeginCommandBuffer(commands_, &begin), VK_SUCCESS);
  auto uploaded = graph::UploadedTexture::record(
      *context, graph::TextureDesc::image2D(graph::kRadianceFormat, 16, 8, 5), {&sky, 1}, commands_,
      "host.sky");
  ASSERT_TRUE(uploaded.ok()) << uploaded.error().message;
  graph::FrameGraph graph;
  const graph::Texture source = mips->add(graph, graph.importTexture("sky", uploaded->import()));
  const graph::Texture cube =
      toCube->add(graph, source, passes::EnvironmentLayout::Equirect,
                  graph.create("cube", graph::TextureDesc::cube(graph::kRadianceFormat, kSize)));
  addFaceReadback(graph, vk_, cube, *readback, kSize);
  ASSERT_TRUE(graph.compile(resources).ok());
  ASSERT_TRUE(graph.execute(resources, commands_).ok());
  ASSERT_EQ(vk_.vkEndCommandBuffer(commands_), VK_SUCCESS);
  submitAndWait();
  uploaded->releaseStaging();

  const auto* texels = reinterpret_cast<const float*>(readback->mapped());
  for (uint32_t texel = 0; texel < kSize * kSize; ++texel) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(texels[texel * 4 + c], sky.pixels[c], 1e-5f) << "texel " << texel;
    }
  }
}

}  // namespace
}  // namespace prism
