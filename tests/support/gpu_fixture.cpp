#include "gpu_fixture.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace prism::test {

void pinLavapipeEnvironment() {
  // Values already set win, so a run can point PRISM_DEVICE/VK_ICD_FILENAMES elsewhere.
  std::filesystem::create_directories(PRISM_XDG_RUNTIME_DIR);
  setenv("XDG_RUNTIME_DIR", PRISM_XDG_RUNTIME_DIR, 0);
  setenv("VK_ICD_FILENAMES", PRISM_LAVAPIPE_ICD, 0);
  setenv("PRISM_DEVICE", "lavapipe", 0);
  setenv("LP_NATIVE_VECTOR_WIDTH", "256", 0);      // one vector width: bit-identical output
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);  // no state carried between runs
}

std::unique_ptr<Context> GpuTest::context_;

void GpuTest::SetUpTestSuite() {
  pinLavapipeEnvironment();
  HeadlessContextOptions options;
  options.validation = true;
  auto created = Context::createHeadless(options);
  ASSERT_TRUE(created.ok()) << created.error().message;
  context_ = std::make_unique<Context>(std::move(created).value());
  const DeviceInfo& info = context_->deviceInfo();
  std::cout << "[ prism    ] device: " << info.name << " (" << info.driverName << ", " << info.driverInfo
            << ")\n";
}

void GpuTest::TearDownTestSuite() {
  if (context_) {
    const ValidationReport report = context_->validationReport();
    EXPECT_EQ(report.errors + report.warnings, 0u) << "while tearing down:\n" << describe(report);
  }
  context_.reset();
}

void GpuTest::SetUp() {
  ASSERT_NE(context_, nullptr) << "no validation-enabled lavapipe context";
  context_->clearValidationReport();
}

void GpuTest::TearDown() {
  const ValidationReport report = context_->validationReport();
  EXPECT_EQ(report.errors, 0u) << describe(report);
  EXPECT_EQ(report.warnings, 0u) << describe(report);
  context_->clearValidationReport();
}

ValidationReport GpuTest::takeValidationReport() {
  ValidationReport report = context_->validationReport();
  context_->clearValidationReport();
  return report;
}

std::string describe(const ValidationReport& report) {
  std::string text = std::to_string(report.errors) + " validation errors, " +
                     std::to_string(report.warnings) + " warnings:\n";
  for (const std::string& message : report.messages) text += "  " + message + "\n";
  return text;
}

}  // namespace prism::test
