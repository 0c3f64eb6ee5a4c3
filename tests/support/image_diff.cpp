#include "image_diff.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace prism::test {

std::string testOutputDir() {
  const std::string dir = PRISM_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path freshOutputDir(const std::filesystem::path& relative) {
  const std::filesystem::path dir = std::filesystem::path(testOutputDir()) / relative;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {

// Compares two PNG files by the thresholds; on failure writes the difference (x16) beside
// the actual and names both.
::testing::AssertionResult compareFiles(const std::filesystem::path& actualPath,
                                        const std::filesystem::path& goldenPath, const std::string& name,
                                        const DiffThresholds& thresholds) {
  const std::filesystem::path diffPath = std::filesystem::path(testOutputDir()) / (name + ".diff.png");
  OIIO::ImageBuf actualBuffer(actualPath.string());
  OIIO::ImageBuf goldenBuffer(goldenPath.string());
  if (!actualBuffer.read() || !goldenBuffer.read()) {
    return ::testing::AssertionFailure() << "cannot read " << actualPath << " or " << goldenPath;
  }
  const OIIO::ImageSpec& a = actualBuffer.spec();
  const OIIO::ImageSpec& g = goldenBuffer.spec();
  if (a.width != g.width || a.height != g.height || a.nchannels != g.nchannels) {
    return ::testing::AssertionFailure()
           << name << ": actual is " << a.width << "x" << a.height << "x" << a.nchannels << ", golden is "
           << g.width << "x" << g.height << "x" << g.nchannels << " (actual at " << actualPath << ")";
  }

  const auto result =
      OIIO::ImageBufAlgo::compare(actualBuffer, goldenBuffer, thresholds.fail, thresholds.fail);
  const double pixels = double(a.width) * a.height;
  const double failedFraction = double(result.nfail) / pixels;
  const bool pass = result.maxerror <= thresholds.hardFail && failedFraction <= thresholds.failFraction &&
                    result.rms_error <= thresholds.maxRms;
  std::ostringstream summary;
  summary << name << ": max error " << result.maxerror << " at (" << result.maxx << ", " << result.maxy
          << "), " << result.nfail << " pixels over " << thresholds.fail << " (" << failedFraction * 100.0
          << "%), rms " << result.rms_error;
  if (pass) return ::testing::AssertionSuccess() << summary.str();

  OIIO::ImageBuf difference = OIIO::ImageBufAlgo::absdiff(actualBuffer, goldenBuffer);
  difference = OIIO::ImageBufAlgo::mul(difference, 16.0f);  // small errors made visible
  const int rgb[] = {0, 1, 2};  // alpha differences would make the picture transparent
  difference = OIIO::ImageBufAlgo::channels(difference, 3, rgb);
  difference.write(diffPath.string());
  return ::testing::AssertionFailure()
         << summary.str() << "\n  actual:     " << actualPath << "\n  difference: " << diffPath << " (x16)";
}

}  // namespace

::testing::AssertionResult matchesGolden(const ImageRgba32f& actual, const std::string& name,
                                         const DiffThresholds& thresholds) {
  namespace fs = std::filesystem;
  const fs::path actualPath = fs::path(testOutputDir()) / (name + ".actual.png");
  const fs::path goldenPath = fs::path(PRISM_GOLDEN_DIR) / (name + ".png");
  if (auto written = writePng(actualPath, actual); !written) {
    return ::testing::AssertionFailure() << written.error().message;
  }

  const char* update = std::getenv("PRISM_UPDATE_GOLDENS");
  if (update != nullptr && std::string(update) == "1") {
    fs::copy_file(actualPath, goldenPath, fs::copy_options::overwrite_existing);
    std::cout << "[ prism    ] golden updated: " << goldenPath << "\n";
    return ::testing::AssertionSuccess();
  }
  if (!fs::exists(goldenPath)) {
    return ::testing::AssertionFailure() << "no golden " << goldenPath << "; review " << actualPath
                                         << " and run with PRISM_UPDATE_GOLDENS=1 to accept it";
  }

  return compareFiles(actualPath, goldenPath, name, thresholds);
}

::testing::AssertionResult matchesImage(const ImageRgba32f& actual, const ImageRgba32f& expected,
                                        const std::string& name, const DiffThresholds& thresholds) {
  namespace fs = std::filesystem;
  const fs::path actualPath = fs::path(testOutputDir()) / (name + ".actual.png");
  const fs::path expectedPath = fs::path(testOutputDir()) / (name + ".expected.png");
  for (const auto& [image, path] : {std::pair{&actual, actualPath}, std::pair{&expected, expectedPath}}) {
    if (auto written = writePng(path, *image); !written) return ::testing::AssertionFailure() << written.error().message;
  }
  return compareFiles(actualPath, expectedPath, name, thresholds);
}

}  // namespace prism::test
