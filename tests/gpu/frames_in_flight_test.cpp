// Frames in flight on a host context: frame 1 is submitted but held on the GPU (its
// submission waits on a timeline semaphore the test signals only at the end) while frames
// 2 and 3 are recorded and submitted through the same GraphResources. Every frame fills a
// transient that grows each frame (so the heap frame 1 uses is outgrown), fills the host's
// own image through an imported view, and copies both into the frame's host-visible
// buffers. The host's validation layer checks synchronization across submissions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

#include "gpu_fixture.hpp"
#include "host_engine.hpp"
#include "passes/fill_pattern.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/graph/graph_resources.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::graph {
namespace {

constexpr uint32_t kCopied = 8;  // texels a side copied out of each frame
constexpr VkDeviceSize kCopyBytes = kCopied * kCopied * 16;
constexpr ResourceState kHostStorage{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
constexpr ResourceState kHostRead{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                                  VK_ACCESS_2_HOST_READ_BIT};

class FramesInFlight : public test::HostEngine {
 protected:
  void SetUp() override {
    HostEngine::SetUp();
    if (HasFatalFailure()) return;
    auto context = Context::createFromHost(hostInfo());
    ASSERT_TRUE(context.ok()) << context.error().message;
    context_.emplace(std::move(*context));
    vk::ContextState& state = vk::stateOf(*context_);
    auto fill = passes::FillPattern::create(state);
    ASSERT_TRUE(fill.ok()) << fill.error().message;
    fill_.emplace(std::move(*fill));
    resources_ = std::make_unique<GraphResources>(*context_);
    resources_->enableTimestamps(true);

    vk::ImageDesc desc;
    desc.format = VK_FORMAT_R32G32B32A32_UINT;
    desc.extent = {kCopied, kCopied, 1};
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    auto image = vk::createImage(state, desc, "host.image");
    ASSERT_TRUE(image.ok()) << image.error().message;
    hostImage_.emplace(std::move(*image));
    for (uint32_t frame = 0; frame < kCommandBuffers; ++frame) {
      for (auto* readback : {&transientReadback_, &hostReadback_}) {
        auto buffer =
            vk::createBuffer(state, {kCopyBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
                             "host.readback");
        ASSERT_TRUE(buffer.ok()) << buffer.error().message;
        readback->push_back(std::move(*buffer));
      }
    }
    // The host's image rests in GENERAL between frames; one set-up submission puts it there.
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    ASSERT_EQ(vk_.vkBeginCommandBuffer(commands_, &begin), VK_SUCCESS);
    vk::imageBarrier(state, commands_, hostImage_->get(), vk::wholeRange(*hostImage_), {}, kHostStorage);
    ASSERT_EQ(vk_.vkEndCommandBuffer(commands_), VK_SUCCESS);
    submitAndWait();

    // Timeline semaphores are the host's own business: Prism's dispatch table has none.
    auto load = [&](const char* name) { return vk_.vkGetDeviceProcAddr(device_, name); };
    createSemaphore_ = reinterpret_cast<PFN_vkCreateSemaphore>(load("vkCreateSemaphore"));
    destroySemaphore_ = reinterpret_cast<PFN_vkDestroySemaphore>(load("vkDestroySemaphore"));
    signalSemaphore_ = reinterpret_cast<PFN_vkSignalSemaphore>(load("vkSignalSemaphore"));
    ASSERT_TRUE(createSemaphore_ && destroySemaphore_ && signalSemaphore_);
    VkSemaphoreTypeCreateInfo timeline{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
    timeline.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO, &timeline};
    ASSERT_EQ(createSemaphore_(device_, &semaphoreInfo, nullptr, &release_), VK_SUCCESS);
  }

  void TearDown() override {
    if (device_ != VK_NULL_HANDLE) vk_.vkDeviceWaitIdle(device_);
    if (release_ != VK_NULL_HANDLE) destroySemaphore_(device_, release_, nullptr);
    resources_.reset();
    transientReadback_.clear();
    hostReadback_.clear();
    hostImage_.reset();
    fill_.reset();
    context_.reset();
    HostEngine::TearDown();
  }

  // Frame `frame` (1-based) into command buffer frame - 1: seeds are the frame number. By
  // default the transient grows from frame 1 to 2 (frame 1's heap is outgrown) and frame 3
  // reuses frame 2's memory.
  void record(uint32_t frame, bool growing = true, bool withHostImage = true) {
    FrameGraph graph;
    const uint32_t size = growing ? kCopied << std::min(frame, 2u) : kCopied;
    struct Filled {
      Texture transient, host;
    };
    const passes::FillPattern& fill = *fill_;
    const Filled& filled = graph.addPass<Filled>(
        "fill",
        [&](Builder& b, Filled& d) {
          d.transient = b.create("scratch", TextureDesc::image2D(VK_FORMAT_R32G32B32A32_UINT, size, size));
          d.transient = b.write(d.transient, Access::StorageWriteCompute);
          if (!withHostImage) return;
          ImportedTexture host;
          host.image = hostImage_->get();
          host.desc = TextureDesc::image2D(VK_FORMAT_R32G32B32A32_UINT, kCopied, kCopied);
          host.usage = hostImage_->desc().usage;
          host.entry = kHostStorage;
          d.host = b.write(b.importTexture("host.image", host), Access::StorageWriteCompute);
        },
        [&fill, size, frame](const Filled& d, PassContext& pass) {
          fill.record(pass.commands(), pass.view(d.transient), {size, size}, frame);
          if (d.host.valid())
            fill.record(pass.commands(), pass.view(d.host), {kCopied, kCopied}, 100 + frame);
        });
    struct Copied {
      Texture transient, host;
      Buffer transientOut, hostOut;
    };
    auto importReadback = [&](Builder& b, const char* name, const vk::Buffer& buffer) {
      ImportedBuffer imported;
      imported.buffer = buffer.get();
      imported.desc = {kCopyBytes};
      imported.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
      imported.hasExit = true;
      imported.exit = kHostRead;
      return b.write(b.importBuffer(name, imported), Access::TransferDst);
    };
    graph.addPass<Copied>(
        "copy",
        [&](Builder& b, Copied& d) {
          d.transient = b.read(filled.transient, Access::TransferSrc);
          d.transientOut = importReadback(b, "readback.transient", transientReadback_[frame - 1]);
          if (!filled.host.valid()) return;
          d.host = b.read(filled.host, Access::TransferSrc);
          d.hostOut = importReadback(b, "readback.host", hostReadback_[frame - 1]);
        },
        [this](const Copied& d, PassContext& pass) {
          VkBufferImageCopy region{};
          region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
          region.imageExtent = {kCopied, kCopied, 1};
          vk_.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.transient),
                                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pass.buffer(d.transientOut), 1,
                                     &region);
          if (!d.host.valid()) return;
          vk_.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.host),
                                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pass.buffer(d.hostOut), 1,
                                     &region);
        });
    const Status compiled = graph.compile(*resources_);
    ASSERT_TRUE(compiled.ok()) << compiled.error().message;
    const VkCommandBuffer commands = commandBuffers_[frame - 1];
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    ASSERT_EQ(vk_.vkBeginCommandBuffer(commands, &begin), VK_SUCCESS);
    const Status executed = graph.execute(*resources_, commands);
    ASSERT_TRUE(executed.ok()) << executed.error().message;
    ASSERT_EQ(vk_.vkEndCommandBuffer(commands), VK_SUCCESS);
  }

  // Submits frame `frame`; frame 1 waits until release() signals the timeline.
  void submit(uint32_t frame) {
    VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    commandInfo.commandBuffer = commandBuffers_[frame - 1];
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = release_;
    wait.value = 1;
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submitInfo.waitSemaphoreInfoCount = frame == 1 ? 1 : 0;
    submitInfo.pWaitSemaphoreInfos = &wait;
    submitInfo.commandBufferInfoCount = 1;
    submitInfo.pCommandBufferInfos = &commandInfo;
    ASSERT_EQ(vk_.vkQueueSubmit2(queue_, 1, &submitInfo, VK_NULL_HANDLE), VK_SUCCESS);
  }

  void release() {
    VkSemaphoreSignalInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SIGNAL_INFO};
    signal.semaphore = release_;
    signal.value = 1;
    ASSERT_EQ(signalSemaphore_(device_, &signal), VK_SUCCESS);
    ASSERT_EQ(vk_.vkQueueWaitIdle(queue_), VK_SUCCESS);
  }

  void expectPattern(const vk::Buffer& buffer, uint32_t seed) {
    std::vector<uint32_t> words(kCopyBytes / 4);
    std::memcpy(words.data(), buffer.mapped(), kCopyBytes);
    for (uint32_t y = 0; y < kCopied; ++y) {
      for (uint32_t x = 0; x < kCopied; ++x) {
        const auto want = passes::fillPatternTexel(x, y, seed);
        for (int c = 0; c < 4; ++c) ASSERT_EQ(words[(y * kCopied + x) * 4 + c], want[c]) << "seed " << seed;
      }
    }
  }

  std::optional<Context> context_;
  std::optional<passes::FillPattern> fill_;
  std::unique_ptr<GraphResources> resources_;
  std::optional<vk::Image> hostImage_;
  std::vector<vk::Buffer> transientReadback_, hostReadback_;
  VkSemaphore release_ = VK_NULL_HANDLE;
  PFN_vkCreateSemaphore createSemaphore_ = nullptr;
  PFN_vkDestroySemaphore destroySemaphore_ = nullptr;
  PFN_vkSignalSemaphore signalSemaphore_ = nullptr;
};

TEST_F(FramesInFlight, FramesRecordedWhileOneIsPendingLeaveItsResourcesAlone) {
  for (uint32_t frame = 1; frame <= 3; ++frame) {
    // Frame 1 is held: nothing has completed while 2 and 3 are recorded.
    ASSERT_TRUE(resources_->beginFrame(frame, 0).ok());
    record(frame);
    if (HasFatalFailure()) return;
    submit(frame);
  }
  const GraphResourceStats pending = resources_->stats();
  release();
  // Frame 1's results are its own: frames 2 and 3 overwrote nothing it used.
  for (uint32_t frame = 1; frame <= 3; ++frame) {
    expectPattern(transientReadback_[frame - 1], frame);
    expectPattern(hostReadback_[frame - 1], 100 + frame);
  }
  EXPECT_EQ(pending.heapsAllocated, 2u) << "frame 2 outgrew frame 1's heap, frame 3 reused frame 2's";
  EXPECT_EQ(resources_->stats().imageViewsCreated - pending.imageViewsCreated, 0u);
  // The host's image kept one view across the three frames (plus one per transient image).
  EXPECT_EQ(pending.imageViewsCreated, 3u);
  // Every frame wrote its own timestamp queries: frame 3's are readable once it completed.
  ASSERT_TRUE(resources_->beginFrame(4, 3).ok());
  auto timings = resources_->passTimings();
  ASSERT_TRUE(timings.ok()) << timings.error().message;
  ASSERT_EQ(timings->size(), 2u);
  EXPECT_EQ((*timings)[0].pass, "fill");
  // TearDown: the host's messenger saw nothing (no in-use object destroyed, no hazard
  // across submissions).
}

TEST_F(FramesInFlight, FramesMayNotGoBackwards) {
  ASSERT_TRUE(resources_->beginFrame(5, 3).ok());
  EXPECT_FALSE(resources_->beginFrame(4, 3).ok());
  EXPECT_FALSE(resources_->beginFrame(6, 2).ok());
  const Status same = resources_->beginFrame(6, 6);
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().message.find("beginFrame(6, 6)"), std::string::npos) << same.error().message;
}

// Without beginFrame, resources assume the previous execute finished: two frames of one
// size then race on the transient's memory while the first is held, and the host's
// cross-submission check reports it. This proves the check is on for the test above.
// (No imported image here: its view would be destroyed under the pending frame.)
TEST_F(FramesInFlight, WithoutBeginFrameTheCrossSubmissionCheckSeesTheRace) {
  for (uint32_t frame = 1; frame <= 2; ++frame) {
    record(frame, false, false);
    if (HasFatalFailure()) return;
    submit(frame);
  }
  release();
  const ValidationReport report = messenger_.report();
  messenger_.clear();
  EXPECT_GT(report.errors, 0u);
  bool hazard = false;
  for (const std::string& message : report.messages)
    hazard = hazard || message.find("SYNC-HAZARD") != std::string::npos;
  EXPECT_TRUE(hazard) << test::describe(report);
}

}  // namespace
}  // namespace prism::graph
