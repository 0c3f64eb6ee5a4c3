// The runtime probes' scheduler on injected, deterministic work-item costs: the budget
// holds every frame, probes are served by priority and staleness, cycles end at the
// pace the budget predicts, and a version goes live only whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "prism/ibl/probe_scheduler.hpp"

namespace prism::ibl {
namespace {

ProbeScheduler withCosts(double face, double mips, double level, double irradiance) {
  ProbeScheduler scheduler;
  scheduler.setCost(ProbeWork::CaptureFace, face);
  scheduler.setCost(ProbeWork::MipChain, mips);
  scheduler.setCost(ProbeWork::PrefilterLevel, level);
  scheduler.setCost(ProbeWork::Irradiance, irradiance);
  return scheduler;
}

double costOf(const ProbeScheduler& scheduler, const std::vector<ProbeWorkItem>& items) {
  double sum = 0.0;
  for (const ProbeWorkItem& item : items) sum += scheduler.cost(item);
  return sum;
}

TEST(ProbeScheduler, NeverPlansMoreThanTheBudgetPlusOneItemAndServesByPriorityAndStaleness) {
  ProbeScheduler scheduler = withCosts(0.3, 0.2, 0.15, 0.4);
  constexpr uint32_t kProbes = 16;
  for (uint32_t i = 0; i < kProbes; ++i) {
    scheduler.addProbe({.priority = float(1 + i % 4), .update = ProbeUpdate::EveryNFrames, .everyFrames = 1});
  }
  constexpr double kBudget = 2.0, kLargestItem = 0.4;
  std::vector<uint64_t> firstLive(kProbes, 0);
  std::vector<uint64_t> cycles(kProbes, 0);
  for (uint64_t frame = 1; frame <= 300; ++frame) {
    const std::vector<ProbeWorkItem> items = scheduler.plan(frame, kBudget);
    EXPECT_LE(costOf(scheduler, items), kBudget + kLargestItem + 1e-9) << "frame " << frame;
    EXPECT_FALSE(items.empty()) << "frame " << frame << ": 16 dirty probes and nothing planned";
    for (uint32_t i = 0; i < kProbes; ++i) {
      if (scheduler.generation(i) > 0 && firstLive[i] == 0) firstLive[i] = frame;
      cycles[i] = scheduler.generation(i);
    }
  }
  for (uint32_t i = 0; i < kProbes; ++i) {
    EXPECT_GT(cycles[i], 0u) << "probe " << i << " starved";
    std::printf("probe %2u priority %u: first version at frame %3llu, %llu cycles in 300 frames\n", i,
                1 + i % 4, (unsigned long long)firstLive[i], (unsigned long long)cycles[i]);
  }
  // Priority first: each priority-4 probe's first version comes before any priority-1's,
  // and over 300 frames a higher priority completes at least as many cycles.
  for (uint32_t high = 3; high < kProbes; high += 4) {
    for (uint32_t low = 0; low < kProbes; low += 4) {
      EXPECT_LT(firstLive[high], firstLive[low]) << high << " before " << low;
      EXPECT_GE(cycles[high], cycles[low]) << high << " against " << low;
    }
  }
  // Staleness: equal priorities take turns (their cycle counts differ by at most one).
  for (uint32_t p = 0; p < 4; ++p) {
    uint64_t most = 0, least = ~0ull;
    for (uint32_t i = p; i < kProbes; i += 4) {
      most = std::max(most, cycles[i]);
      least = std::min(least, cycles[i]);
    }
    EXPECT_LE(most - least, 1u) << "priority " << p + 1;
  }
}

TEST(ProbeScheduler, CompletesACycleEveryKFramesAsTheBudgetPredicts) {
  // 16 items of 0.5 ms (6 faces, the mips, 8 levels, irradiance) under 2 ms: 4 frames.
  ProbeScheduler scheduler = withCosts(0.5, 0.5, 0.5, 0.5);
  const uint32_t probe = scheduler.addProbe({.update = ProbeUpdate::EveryNFrames, .everyFrames = 1});
  uint64_t generation = 0;
  std::map<uint64_t, uint64_t> cycleOfFrame;
  for (uint64_t frame = 0; frame < 40; ++frame) {
    const auto items = scheduler.plan(frame, 2.0);
    ASSERT_EQ(items.size(), 4u) << "frame " << frame;
    if (frame > 0 && frame % 4 == 0) {
      EXPECT_EQ(scheduler.generation(probe), generation + 1) << "frame " << frame;
      generation = scheduler.generation(probe);
    } else {
      EXPECT_EQ(scheduler.generation(probe), generation) << "frame " << frame;
    }
    // Every item of a cycle belongs to the state snapshotted at its first face.
    EXPECT_EQ(scheduler.snapshotFrame(probe), frame - frame % 4);
    EXPECT_EQ(items.front().startsCycle, frame % 4 == 0);
    EXPECT_EQ(items.back().completesCycle, frame % 4 == 3);
  }
  EXPECT_EQ(generation, 9u);
}

TEST(ProbeScheduler, ShadingReadsThePreviousVersionUntilTheNewOneIsWhole) {
  ProbeScheduler scheduler = withCosts(1.0, 1.0, 1.0, 1.0);
  const uint32_t probe = scheduler.addProbe({});
  EXPECT_EQ(scheduler.state(probe), ProbeState::Stale);
  const uint32_t before = scheduler.liveSlot(probe);
  for (uint64_t frame = 0; frame < 16; ++frame) {
    for (const ProbeWorkItem& item : scheduler.plan(frame, 1.0))
      EXPECT_NE(item.slot, scheduler.liveSlot(probe));
    EXPECT_EQ(scheduler.liveSlot(probe), before) << "frame " << frame;
    EXPECT_EQ(scheduler.generation(probe), 0u);
  }
  EXPECT_EQ(scheduler.state(probe), ProbeState::Updating);
  EXPECT_TRUE(scheduler.plan(16, 1.0).empty()) << "Once: nothing more after its version";
  EXPECT_NE(scheduler.liveSlot(probe), before);
  EXPECT_EQ(scheduler.generation(probe), 1u);
  EXPECT_EQ(scheduler.state(probe), ProbeState::Live);
}

TEST(ProbeScheduler, DirtyDuringACycleQueuesOneMoreAndNeverRestartsIt) {
  ProbeScheduler scheduler = withCosts(1.0, 1.0, 1.0, 1.0);
  const uint32_t probe = scheduler.addProbe({.update = ProbeUpdate::OnDemand});
  uint64_t frame = 0;
  for (; frame < 5; ++frame) scheduler.plan(frame, 1.0);
  for (int i = 0; i < 3; ++i) scheduler.markDirty(probe);  // a scene that keeps moving
  for (; frame < 16; ++frame) EXPECT_FALSE(scheduler.plan(frame, 1.0).front().startsCycle) << frame;
  const auto next = scheduler.plan(frame++, 1.0);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_TRUE(next.front().startsCycle) << "one more cycle, after the first ended";
  EXPECT_EQ(scheduler.generation(probe), 1u);
  for (; frame < 32; ++frame) scheduler.plan(frame, 1.0);
  EXPECT_TRUE(scheduler.plan(frame, 1.0).empty()) << "three marks, one more cycle";
  EXPECT_EQ(scheduler.generation(probe), 2u);
}

TEST(ProbeScheduler, UpdateNowRunsAWholeCycleInOneFrame) {
  ProbeScheduler scheduler = withCosts(1.0, 1.0, 1.0, 1.0);
  const uint32_t a = scheduler.addProbe({.update = ProbeUpdate::OnDemand});
  const uint32_t b = scheduler.addProbe({.update = ProbeUpdate::OnDemand});
  scheduler.updateNow(b);
  const auto items = scheduler.plan(0, 1.0);
  ASSERT_EQ(items.size(), ProbeCycleShape{}.items());
  for (const ProbeWorkItem& item : items) EXPECT_EQ(item.probe, b);
  scheduler.plan(1, 1.0);
  EXPECT_EQ(scheduler.generation(b), 1u);
  EXPECT_EQ(scheduler.generation(a), 0u);
}

TEST(ProbeScheduler, ABlockedCycleKeepsNewCyclesFromStartingInTheBudgetLeft) {
  // 16 probes always due, costs as measured on lavapipe (BENCHMARKS.md): the budget
  // finishes cycles under way before it starts others, so few are ever half done.
  ProbeScheduler scheduler = withCosts(1.4, 1.0, 4.3, 6.2);
  for (uint32_t i = 0; i < 16; ++i) scheduler.addProbe({.update = ProbeUpdate::EveryNFrames, .everyFrames = 1});
  uint32_t mostUnderWay = 0;
  for (uint64_t frame = 1; frame <= 300; ++frame) {
    scheduler.plan(frame, 9.5);
    uint32_t underWay = 0;
    for (uint32_t i = 0; i < 16; ++i) underWay += scheduler.state(i) == ProbeState::Updating ? 1 : 0;
    mostUnderWay = std::max(mostUnderWay, underWay);
  }
  EXPECT_LE(mostUnderWay, 2u);
}

TEST(ProbeScheduler, AStaticProbeIsLiveAtOnceAndNeverPlanned) {
  ProbeScheduler scheduler = withCosts(1.0, 1.0, 1.0, 1.0);
  const uint32_t baked = scheduler.addStaticProbe();
  EXPECT_EQ(scheduler.state(baked), ProbeState::Live);
  EXPECT_EQ(scheduler.generation(baked), 1u);
  scheduler.markDirty(baked);
  scheduler.updateNow(baked);
  for (uint64_t frame = 1; frame <= 20; ++frame) EXPECT_TRUE(scheduler.plan(frame, 100.0).empty());
  EXPECT_EQ(scheduler.liveSlot(baked), 0u);
  EXPECT_EQ(scheduler.generation(baked), 1u);
}

TEST(ProbeScheduler, MeasuredCostsReplaceTheSetOnesAsTheMedianOfTheLastEight) {
  ProbeScheduler scheduler = withCosts(1.0, 1.0, 1.0, 1.0);
  const ProbeWorkItem face2{0, ProbeWork::CaptureFace, 2}, face5{0, ProbeWork::CaptureFace, 5};
  scheduler.measured(face2, 550.0);  // a first use that compiled the shader
  EXPECT_DOUBLE_EQ(scheduler.cost(face2), 550.0);
  scheduler.measured(face5, 5.0);
  scheduler.measured(face2, 4.0);
  EXPECT_DOUBLE_EQ(scheduler.cost(face2), 5.0) << "the faces share one cost; the outlier is outvoted";
  scheduler.setCost(ProbeWork::CaptureFace, 1.0);
  EXPECT_DOUBLE_EQ(scheduler.cost(face5), 5.0) << "a measurement wins over a set cost";
  for (int i = 0; i < 8; ++i) scheduler.measured(face2, 5.0);
  scheduler.measured(face2, 550.0);
  EXPECT_DOUBLE_EQ(scheduler.cost(face2), 5.0) << "an outlier among the last eight moves nothing";
  // Each prefiltered level keeps its own.
  const ProbeWorkItem level1{0, ProbeWork::PrefilterLevel, 1}, level3{0, ProbeWork::PrefilterLevel, 3};
  scheduler.measured(level1, 3.0);
  EXPECT_DOUBLE_EQ(scheduler.cost(level1), 3.0);
  EXPECT_DOUBLE_EQ(scheduler.cost(level3), 1.0);
  // The plan follows: 5 ms faces under a 6 ms budget go one a frame.
  scheduler.addProbe({});
  EXPECT_EQ(scheduler.plan(0, 6.0).size(), 1u);
}

}  // namespace
}  // namespace prism::ibl
