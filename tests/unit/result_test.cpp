#include <gtest/gtest.h>

#include <memory>

#include "prism/result.hpp"
#include "prism/try.hpp"

namespace prism {
namespace {

Result<int> half(int value) {
  if (value % 2 != 0) return Error{"half: " + std::to_string(value) + " is odd"};
  return value / 2;
}

Result<int> quarter(int value) {
  PRISM_TRY_ASSIGN(const int halved, half(value));
  return half(halved);
}

Status checkPositive(int value) {
  if (value <= 0) return Error{"not positive"};
  return {};
}

Status checkAll(int a, int b) {
  PRISM_TRY(checkPositive(a));
  PRISM_TRY(checkPositive(b));
  return {};
}

TEST(Result, CarriesValueOrError) {
  const Result<int> good = half(8);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good.value(), 4);
  const Result<int> bad = half(7);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "half: 7 is odd");
}

TEST(Result, TryAssignPropagatesTheFirstError) {
  EXPECT_EQ(quarter(12).value(), 3);
  EXPECT_EQ(quarter(6).error().message, "half: 3 is odd");
  EXPECT_EQ(quarter(5).error().message, "half: 5 is odd");
}

TEST(Result, TryPropagatesStatus) {
  EXPECT_TRUE(checkAll(1, 2).ok());
  EXPECT_EQ(checkAll(1, -2).error().message, "not positive");
}

TEST(Result, HoldsMoveOnlyValues) {
  Result<std::unique_ptr<int>> result = std::make_unique<int>(5);
  std::unique_ptr<int> taken = std::move(result).value();
  EXPECT_EQ(*taken, 5);
}

}  // namespace
}  // namespace prism
