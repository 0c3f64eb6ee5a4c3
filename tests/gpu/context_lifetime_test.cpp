// Destroying a Context leaves nothing behind: no Vulkan object it created (the validation
// layer's object tracker names each one still alive at vkDestroyDevice; headless contexts
// hand those messages to onValidationMessage, a host's own messenger sees them), and no
// host allocation made through the VkAllocationCallbacks it was given.
#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "counting_allocator.hpp"
#include "gpu_fixture.hpp"
#include "host_engine.hpp"
#include "pattern_frame.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/showcase_scene.hpp"
#include "vk/context_state.hpp"
#include "vk/debug_names.hpp"

namespace prism {
namespace {

// Every validation message a context saw, its destruction's included.
struct Messages {
  std::mutex mutex;
  std::vector<std::string> lines;
  std::string all() {
    std::lock_guard lock(mutex);
    std::string joined;
    for (const std::string& line : lines) joined += line + "\n";
    return joined;
  }
};

HeadlessContextOptions collectingOptions(const std::shared_ptr<Messages>& messages) {
  test::pinLavapipeEnvironment();
  HeadlessContextOptions options;
  options.validation = true;
  options.onValidationMessage = [messages](const std::string& line) {
    std::lock_guard lock(messages->mutex);
    messages->lines.push_back(line);
  };
  return options;
}

TEST(ContextLifetime, AHeadlessContextLeavesNoObjectAliveAfterAShowcaseFrame) {
  auto messages = std::make_shared<Messages>();
  {
    auto context = Context::createHeadless(collectingOptions(messages));
    ASSERT_TRUE(context.ok()) << context.error().message;
    auto renderer = render::OfflineRenderer::create(*context);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    auto showcase = scene::GpuScene::upload(*context, scene::showcaseScene());
    const scene::Scene roomScene = scene::defaultScene();
    auto room = scene::GpuScene::upload(*context, roomScene);
    ASSERT_TRUE(showcase.ok() && room.ok());
    render::FrameSettings settings;
    settings.width = 32;
    settings.height = 18;
    settings.forward.camera = scene::showcaseScene().cameras.front().viewCamera(32.0f / 18.0f);
    const auto frame = renderer->render(
        *context, *showcase, render::EnvironmentSource::capture(*room, roomScene.probe, 16), settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
  }
  EXPECT_EQ(messages->all(), "") << "the context's destruction found objects alive (or other messages)";
}

// The check above can fail: an object left alive is named at the context's destruction.
TEST(ContextLifetime, TheObjectTrackerNamesAnObjectLeftAlive) {
  auto messages = std::make_shared<Messages>();
  {
    auto context = Context::createHeadless(collectingOptions(messages));
    ASSERT_TRUE(context.ok()) << context.error().message;
    vk::ContextState& state = vk::stateOf(*context);
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkSampler sampler = VK_NULL_HANDLE;
    ASSERT_EQ(state.vk.vkCreateSampler(state.device, &info, state.callbacks, &sampler), VK_SUCCESS);
    vk::setName(state, sampler, "test.left_alive");
  }
  const std::string all = messages->all();
  EXPECT_NE(all.find("VkSampler"), std::string::npos) << all;
  EXPECT_NE(all.find("test.left_alive"), std::string::npos) << all;
}

// 50 headless contexts, each running a frame graph: every host allocation made through the
// callbacks (Prism's, the loader's, the layer's and the driver's for them) is freed.
TEST(ContextLifetime, FiftyHeadlessContextsFreeEveryHostAllocation) {
  test::CountingAllocator counter;
  auto messages = std::make_shared<Messages>();
  for (uint32_t cycle = 0; cycle < 50; ++cycle) {
    {
      HeadlessContextOptions options = collectingOptions(messages);
      options.allocationCallbacks = counter.callbacks();
      auto context = Context::createHeadless(options);
      ASSERT_TRUE(context.ok()) << context.error().message;
      auto frame = test::PatternFrame::create(*context);
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      graph::GraphResources resources(*context);
      const Status ran = frame->run(*context, resources, 32 + cycle, cycle);
      ASSERT_TRUE(ran.ok()) << ran.error().message;
      ASSERT_GT(counter.liveAllocations(), 0u) << "a live context holds nothing through the callbacks";
    }
    ASSERT_EQ(counter.liveAllocations(), 0u)
        << "after cycle " << cycle << ": " << counter.liveBytes() << " bytes";
  }
  EXPECT_GT(counter.totalAllocations(), 50u) << "the callbacks were not used";
  EXPECT_EQ(messages->all(), "");
}

// A host's device lives on; Prism's contexts on it come and go. What Prism allocated
// through the host's callbacks is freed each time (the host's messenger, checked in
// TearDown after vkDestroyDevice, names any object Prism left alive).
using test::HostEngine;

TEST_F(HostEngine, FiftyHostContextsFreeEveryHostAllocation) {
  test::CountingAllocator counter;
  HostContextInfo info = hostInfo();
  info.allocationCallbacks = counter.callbacks();
  const test::PatternFrame::Executor recordAndSubmit = [this](graph::FrameGraph& graph,
                                                              graph::GraphResources& resources) -> Status {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (vk_.vkBeginCommandBuffer(commands_, &begin) != VK_SUCCESS)
      return Error{"vkBeginCommandBuffer failed"};
    const Status recorded = graph.execute(resources, commands_);
    if (vk_.vkEndCommandBuffer(commands_) != VK_SUCCESS) return Error{"vkEndCommandBuffer failed"};
    if (!recorded) return recorded;
    submitAndWait();
    return {};
  };
  for (uint32_t cycle = 0; cycle < 50; ++cycle) {
    {
      auto context = Context::createFromHost(info);
      ASSERT_TRUE(context.ok()) << context.error().message;
      auto frame = test::PatternFrame::create(*context);
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      graph::GraphResources resources(*context);
      const Status ran = frame->run(*context, resources, 32 + cycle, cycle, recordAndSubmit);
      ASSERT_TRUE(ran.ok()) << ran.error().message;
      ASSERT_GT(counter.liveAllocations(), 0u) << "Prism's objects hold nothing through the callbacks";
    }
    ASSERT_EQ(counter.liveAllocations(), 0u)
        << "after cycle " << cycle << ": " << counter.liveBytes() << " bytes";
  }
  EXPECT_GT(counter.totalAllocations(), 50u) << "the callbacks were not used";
}

}  // namespace
}  // namespace prism
