// The device-memory budget and allocation failures: past the budget, or when the device
// refuses memory (injected: lavapipe never does), the call that needed it fails with an
// error naming the resource, and the context goes on working for smaller work.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu_fixture.hpp"
#include "pattern_frame.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism {
namespace {

constexpr uint64_t kBudget = 8ull << 20;

struct BudgetedContext {
  std::shared_ptr<std::vector<std::string>> messages = std::make_shared<std::vector<std::string>>();
  std::optional<Context> context;

  explicit BudgetedContext(uint64_t budget) {
    test::pinLavapipeEnvironment();
    HeadlessContextOptions options;
    options.validation = true;
    options.deviceMemoryBudget = budget;
    options.onValidationMessage = [list = messages](const std::string& line) { list->push_back(line); };
    auto made = Context::createHeadless(options);
    EXPECT_TRUE(made.ok()) << made.error().message;
    if (made.ok()) context.emplace(std::move(*made));
  }
};

TEST(DeviceMemoryBudget, AGraphPastTheBudgetIsANamedErrorAndSmallerGraphsStillRun) {
  BudgetedContext budgeted(kBudget);
  ASSERT_TRUE(budgeted.context);
  Context& context = *budgeted.context;
  {
    auto frame = test::PatternFrame::create(context);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    graph::GraphResources resources(context);
    // 1024^2 RGBA32_UINT: a 16 MiB transient heap.
    const Status tooLarge = frame->run(context, resources, 1024, 1);
    ASSERT_FALSE(tooLarge.ok());
    EXPECT_NE(
        tooLarge.error().message.find("frame graph transient heap 0: 16777216 bytes of device memory would "
                                      "exceed the budget of 8388608 bytes"),
        std::string::npos)
        << tooLarge.error().message;
    EXPECT_LE(context.deviceBytesReserved(), kBudget);
    for (uint32_t size : {256u, 1024u / 2, 64u}) {
      const Status fits = frame->run(context, resources, size, size);
      EXPECT_TRUE(fits.ok()) << size << ": " << fits.error().message;
    }
    EXPECT_LE(context.deviceBytesReserved(), kBudget);
  }
  // Any resource, not only graph heaps: a buffer past the budget names itself.
  auto big =
      vk::createBuffer(vk::stateOf(context), {kBudget + 1, VK_BUFFER_USAGE_TRANSFER_DST_BIT}, "test.too_big");
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("buffer 'test.too_big'"), std::string::npos) << big.error().message;
  EXPECT_EQ(context.deviceBytesInUse(), 0u) << "a failed allocation keeps nothing";
  budgeted.context.reset();
  EXPECT_TRUE(budgeted.messages->empty()) << budgeted.messages->front();
}

TEST(DeviceMemoryBudget, AnInjectedAllocationFailureIsANamedErrorAndTheNextFrameRuns) {
  BudgetedContext budgeted(0);
  ASSERT_TRUE(budgeted.context);
  Context& context = *budgeted.context;
  {
    auto frame = test::PatternFrame::create(context);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    graph::GraphResources resources(context);
    // The readback buffer's block is the first vkAllocateMemory, the transient heap the second.
    vk::stateOf(context).memory->failAllocationAfter(1);
    const Status failed = frame->run(context, resources, 128, 1);
    ASSERT_FALSE(failed.ok());
    EXPECT_NE(failed.error().message.find("frame graph transient heap 0"), std::string::npos)
        << failed.error().message;
    EXPECT_NE(failed.error().message.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos)
        << failed.error().message;
    for (uint32_t seed = 2; seed < 5; ++seed) {
      const Status ran = frame->run(context, resources, 128, seed);
      EXPECT_TRUE(ran.ok()) << ran.error().message;
    }
    // A heap that has to grow past a shared block (2048^2: 64 MiB, a block of its own) fails
    // too, and nothing refers to the smaller heap it retired.
    vk::stateOf(context).memory->failAllocationAfter(0);
    EXPECT_FALSE(frame->run(context, resources, 2048, 5).ok());
    EXPECT_TRUE(frame->run(context, resources, 2048, 6).ok());
    EXPECT_TRUE(frame->run(context, resources, 128, 7).ok());
  }
  EXPECT_EQ(context.deviceBytesInUse(), 0u);
  budgeted.context.reset();
  EXPECT_TRUE(budgeted.messages->empty()) << budgeted.messages->front();
}

}  // namespace
}  // namespace prism
