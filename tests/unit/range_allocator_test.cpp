#include "vk/range_allocator.hpp"

#include <gtest/gtest.h>

namespace prism::vk {
namespace {

TEST(RangeAllocator, AlignsEveryAllocation) {
  RangeAllocator ranges(1024);
  EXPECT_EQ(ranges.allocate(10, 1), 0u);
  EXPECT_EQ(ranges.allocate(16, 64), 64u);  // 10..63 skipped for alignment
  EXPECT_EQ(ranges.allocate(4, 4), 12u);    // the padding before 64 is reused
  EXPECT_EQ(ranges.bytesInUse(), 30u);
}

TEST(RangeAllocator, RefusesWhatDoesNotFit) {
  RangeAllocator ranges(256);
  EXPECT_FALSE(ranges.allocate(257, 1).has_value());
  EXPECT_FALSE(ranges.allocate(0, 1).has_value());
  EXPECT_EQ(ranges.allocate(256, 256), 0u);
  EXPECT_FALSE(ranges.allocate(1, 1).has_value());
}

TEST(RangeAllocator, CoalescesFreedNeighbours) {
  RangeAllocator ranges(300);
  const auto a = *ranges.allocate(100, 1);
  const auto b = *ranges.allocate(100, 1);
  const auto c = *ranges.allocate(100, 1);
  ranges.free(a, 100);
  ranges.free(c, 100);
  EXPECT_EQ(ranges.freeRangeCount(), 2u);
  EXPECT_FALSE(ranges.allocate(200, 1).has_value());  // fragmented
  ranges.free(b, 100);
  EXPECT_EQ(ranges.freeRangeCount(), 1u);
  EXPECT_EQ(ranges.bytesInUse(), 0u);
  EXPECT_EQ(ranges.allocate(300, 1), 0u);  // whole again
}

TEST(RangeAllocator, ReusesFreedSpaceFirstFit) {
  RangeAllocator ranges(1000);
  const auto a = *ranges.allocate(100, 1);
  (void)*ranges.allocate(100, 1);
  ranges.free(a, 100);
  EXPECT_EQ(ranges.allocate(50, 1), 0u);
  EXPECT_EQ(ranges.allocate(50, 1), 50u);
  EXPECT_EQ(ranges.allocate(50, 1), 200u);
}

}  // namespace
}  // namespace prism::vk
