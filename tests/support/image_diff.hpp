// Golden-image comparison through OpenImageIO's ImageBufAlgo::compare. The actual
// image is written as the 8-bit sRGB PNG it would be on disk and compared with
// tests/golden/<name>.png; on failure the actual and a difference image land under the
// build folder and their paths are printed. PRISM_UPDATE_GOLDENS=1 rewrites the golden.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "prism/image.hpp"

namespace prism::test {

// Errors are in encoded [0, 1] units (1/255 is one 8-bit step). Defaults follow
// OpenImageIO's testsuite: fail 0.004, 0.02% of pixels may exceed it, hard fail 0.012.
struct DiffThresholds {
  float fail = 0.004f;           // a pixel counts as failing above this error
  float failFraction = 0.0002f;  // fraction of pixels allowed to fail
  float hardFail = 0.012f;       // no pixel may exceed this
  float maxRms = 0.002f;         // root-mean-square error over all channels
};

::testing::AssertionResult matchesGolden(const ImageRgba32f& actual, const std::string& name,
                                         const DiffThresholds& thresholds = {});

// The same comparison between two images made by the test (a tool's output against
// another's); both are written under the build folder as <name>.actual/.expected.png.
::testing::AssertionResult matchesImage(const ImageRgba32f& actual, const ImageRgba32f& expected,
                                        const std::string& name, const DiffThresholds& thresholds = {});

// Where tests write what they produce (inside the build folder).
std::string testOutputDir();
// An empty folder at testOutputDir()/relative (what an earlier run left there removed).
std::filesystem::path freshOutputDir(const std::filesystem::path& relative);

}  // namespace prism::test
