// The glTF accessor bounds arithmetic (prism/scene/accessor_span.hpp) against a plain
// 128-bit reference over extreme offsets, strides, counts and view sizes: no 64-bit
// wrap-around ever lets an accessor that runs past its view through.
#include "prism/scene/accessor_span.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace prism::scene {
namespace {

// Values where 64-bit arithmetic breaks: 0, 1, small, powers of two and their
// neighbours, and the top of the range.
std::vector<uint64_t> extremes() {
  std::vector<uint64_t> values = {0, 1, 2, 3, 4, 12, 16, 36, 255, 4096};
  for (int bit = 8; bit < 64; bit += 4) {
    const uint64_t power = uint64_t(1) << bit;
    values.insert(values.end(), {power - 1, power, power + 1});
  }
  values.insert(values.end(), {UINT64_MAX - 47, UINT64_MAX - 1, UINT64_MAX});
  return values;
}

__extension__ typedef unsigned __int128 Wide;  // GCC's 128-bit integer: the reference cannot wrap

// Whether the accessor fits, computed in 128 bits: the last element ends inside the view.
bool fits(uint64_t offset, uint64_t count, uint64_t byteStride, uint64_t element, uint64_t view) {
  const uint64_t stride = byteStride != 0 ? byteStride : element;
  if (count == 0 || element == 0 || stride < element) return false;
  const Wide end = Wide(offset) + Wide(stride) * (count - 1) + element;
  return end <= view;
}

TEST(AccessorSpan, AgreesWithA128BitReferenceOverExtremeValues) {
  const std::vector<uint64_t> values = extremes();
  std::mt19937_64 random(29);
  const auto pick = [&] { return values[random() % values.size()]; };
  const uint64_t elements[] = {1, 2, 4, 8, 12, 16, 64};
  uint32_t accepted = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const uint64_t offset = pick(), count = pick(), stride = trial % 3 == 0 ? 0 : pick(), view = pick();
    const uint64_t element = elements[random() % std::size(elements)];
    std::string problem;
    const AccessorSpan span = accessorSpan(offset, count, stride, element, view, problem);
    const bool expected = fits(offset, count, stride, element, view);
    ASSERT_EQ(problem.empty(), expected) << "offset " << offset << " count " << count << " stride " << stride
                                         << " element " << element << " view " << view << ": " << problem;
    if (expected) {
      ++accepted;
      ASSERT_EQ(span.count, count);
      ASSERT_EQ(span.offset, offset);
    } else {
      ASSERT_EQ(span.count, 0u);
    }
  }
  EXPECT_GT(accepted, 1000u) << "the trials should include accessors that fit";
}

TEST(AccessorSpan, RangeFitsNeverWraps) {
  EXPECT_TRUE(rangeFits(0, 36, 36));
  EXPECT_FALSE(rangeFits(1, 36, 36));
  EXPECT_FALSE(rangeFits(UINT64_MAX, 2, 36));  // offset + length wraps to 1
  EXPECT_FALSE(rangeFits(2, UINT64_MAX, 36));
  EXPECT_TRUE(rangeFits(36, 0, 36));
}

}  // namespace
}  // namespace prism::scene
