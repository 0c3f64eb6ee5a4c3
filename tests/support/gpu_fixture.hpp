// GPU test fixture: one validation-enabled lavapipe context per test suite, with
// synchronization validation on. Every test fails if the messenger saw any error or
// warning during it.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "prism/context.hpp"
#include "vk/context_state.hpp"

namespace prism::test {

class GpuTest : public ::testing::Test {
 public:
  static void SetUpTestSuite();
  static void TearDownTestSuite();

 protected:
  void SetUp() override;
  void TearDown() override;

  Context& context() { return *context_; }
  vk::ContextState& state() { return vk::stateOf(*context_); }

  // For tests that provoke validation messages on purpose: returns what was seen so
  // far and forgets it, so TearDown only judges what came after.
  ValidationReport takeValidationReport();

 private:
  static std::unique_ptr<Context> context_;
};

// Sets the variables that select lavapipe and make its output repeatable (DESIGN.md):
// VK_ICD_FILENAMES, PRISM_DEVICE, LP_NATIVE_VECTOR_WIDTH=256, MESA_SHADER_CACHE_DISABLE,
// and an existing XDG_RUNTIME_DIR. Variables already set are left alone.
void pinLavapipeEnvironment();

// Prints every message of `report`, one a line, for a failing assertion.
std::string describe(const ValidationReport& report);

}  // namespace prism::test
