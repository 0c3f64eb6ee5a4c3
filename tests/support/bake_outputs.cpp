#include "bake_outputs.hpp"
#include "image/exr_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "math/cube_map.hpp"
#include "prism/image/ktx2.hpp"

namespace prism::test {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

math::Sh9 readSh9(const fs::path& path) {
  const std::string text = readText(path);
  math::Sh9 sh;
  size_t at = text.find("\"coefficients\"");
  EXPECT_NE(at, std::string::npos) << text;
  const char* cursor = text.c_str() + at;
  for (int i = 0; i < 27 && at != std::string::npos; ++i) {
    while (*cursor != '\0' && std::string("-0123456789").find(*cursor) == std::string::npos) ++cursor;
    char* end = nullptr;
    const double value = std::strtod(cursor, &end);
    EXPECT_NE(end, cursor) << "coefficient " << i << " in " << text;
    EXPECT_TRUE(std::isfinite(value)) << text;
    sh.coefficients[i / 3][i % 3] = value;
    cursor = end;
  }
  return sh;
}

void expectFiniteOutputs(const fs::path& out, bool nonNegative) {
  size_t files = 0;
  auto check = [&](const std::vector<float>& pixels, const std::string& what) {
    for (size_t i = 0; i < pixels.size(); ++i) {
      ASSERT_TRUE(std::isfinite(pixels[i])) << what << " value " << i;
      if (nonNegative) {
        ASSERT_GE(pixels[i], 0.0f) << what << " value " << i;
      }
    }
  };
  for (const auto& entry : fs::directory_iterator(out)) {
    const fs::path& path = entry.path();
    if (path.extension() == ".exr") {
      const auto image = image::readExr(path, 32768);  // the raw pixels, cube strips included
      ASSERT_TRUE(image.ok()) << image.error().message;
      check(image->rgba, path.filename().string());
      ++files;
    } else if (path.extension() == ".ktx2") {
      const auto chain = loadKtx2Cube(path);
      ASSERT_TRUE(chain.ok()) << chain.error().message;
      for (const CubeRgba32f& level : *chain) {
        for (const ImageRgba32f& face : level.faces) check(face.pixels, path.filename().string());
      }
      ++files;
    } else if (path.extension() == ".json") {
      const std::string text = readText(path);
      EXPECT_EQ(text.find("nan"), std::string::npos) << path;
      EXPECT_EQ(text.find("inf"), std::string::npos) << path;
    }
  }
  EXPECT_GE(files, 5u) << "environment, irradiance, brdf_lut, specular.ktx2 and the specular levels";
  readSh9(out / "sh9.json");
}

double equirectIntegral(const ImageRgba32f& image) {
  double sum = 0.0;
  for (uint32_t y = 0; y < image.height; ++y) {
    const double omega = 2.0 * kPi / image.width *
                         (std::cos(kPi * y / image.height) - std::cos(kPi * (y + 1) / image.height));
    for (uint32_t x = 0; x < image.width; ++x) sum += image.at(x, y)[1] * omega;
  }
  return sum;
}

double cubeIntegral(const CubeRgba32f& cube) {
  double sum = 0.0;
  for (const ImageRgba32f& face : cube.faces) {
    for (uint32_t y = 0; y < cube.size; ++y) {
      for (uint32_t x = 0; x < cube.size; ++x) sum += face.at(x, y)[1] * math::cubeTexelSolidAngle(x, y, cube.size);
    }
  }
  return sum;
}

double integralFromSh9(const math::Sh9& sh) { return sh.coefficients[0][1] * 2.0 * std::sqrt(kPi); }

}  // namespace prism::test
