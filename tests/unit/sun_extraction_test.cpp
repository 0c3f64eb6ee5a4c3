// The sun taken out of an equirect: a smooth sky plus a known disc sun is split into that
// sky and that sun; an environment with no sun is a named error.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

#include "prism/image/sun_extraction.hpp"
#include "sun_sky.hpp"

namespace prism {
namespace {

const test::DiscSun kSun = test::daylightSun();

float degreesBetween(const glm::vec3& a, const glm::vec3& b) {
  return glm::degrees(std::acos(std::min(1.0f, glm::dot(a, b))));
}

TEST(SunExtraction, SplitsASkyWithADiscSunIntoThatSkyAndThatSun) {
  ImageRgba32f image = test::sunSky(1024, kSun);
  const ImageRgba32f sky = test::sunSky(1024, kSun, false);
  auto sun = extractSun(image, "sky.exr");
  ASSERT_TRUE(sun.ok()) << sun.error().message;
  std::printf(
      "sun: %.4f degrees off, illuminance %.4f of the disc's, radius %.3f of it, %u texels, %.1f%% of the "
      "energy\n",
      degreesBetween(sun->direction, kSun.direction), sun->illuminance / kSun.illuminance(),
      sun->angularRadius / kSun.angularRadius, sun->texels, 100.0f * sun->energyShare);
  EXPECT_LT(degreesBetween(sun->direction, kSun.direction), 0.1f);
  EXPECT_NEAR(sun->illuminance / kSun.illuminance(), 1.0f, 0.01f);
  EXPECT_NEAR(sun->angularRadius / kSun.angularRadius, 1.0f, 0.1f);
  const glm::vec3 colour = kSun.radiance / kSun.radiance.r;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sun->color[c], colour[c], 0.01f) << "channel " << c;
  // The residual is the sky: the disc is filled with its surroundings.
  double worst = 0.0;
  for (size_t i = 0; i < image.pixels.size(); ++i)
    worst = std::max(worst, std::abs(double(image.pixels[i]) - sky.pixels[i]) / (sky.pixels[i] + 1e-3));
  EXPECT_LT(worst, 0.02) << "the residual against the sky, worst texel";
}

TEST(SunExtraction, AnEnvironmentWithoutASunIsANamedError) {
  ImageRgba32f sky = test::sunSky(256, kSun, false);
  const ImageRgba32f before = sky;
  const auto none = extractSun(sky, "overcast.exr");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("overcast.exr: no sun"), std::string::npos) << none.error().message;
  EXPECT_EQ(sky.pixels, before.pixels) << "a failed extraction leaves the image as it was";

  // Bright but not compact (a lit edge of a building, not a sun): no sun either.
  ImageRgba32f window = test::sunSky(256, kSun, false);
  for (uint32_t x = 100; x < 160; ++x)
    window.at(x, 40)[0] = window.at(x, 40)[1] = window.at(x, 40)[2] = 5000.0f;
  const auto notCompact = extractSun(window, "window.exr");
  ASSERT_FALSE(notCompact.ok());
  EXPECT_NE(notCompact.error().message.find("degrees from its centre"), std::string::npos)
      << notCompact.error().message;

  ImageRgba32f square = ImageRgba32f::filled(64, 64, 1, 1, 1, 1);
  const auto notEquirect = extractSun(square, "square.exr");
  ASSERT_FALSE(notEquirect.ok());
  EXPECT_NE(notEquirect.error().message.find("2:1"), std::string::npos) << notEquirect.error().message;
}

TEST(SunExtraction, SunJsonCarriesAKhrLightsPunctualDirectionalLight) {
  SunLight sun;
  sun.direction = {0.0f, 1.0f, 0.0f};
  sun.angularRadius = 0.5f;
  sun.intensity = 3.0f;
  const std::string json = sunJson(sun);
  EXPECT_NE(json.find("\"type\": \"directional\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"angularRadius\": 0.5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"intensity\": 3"), std::string::npos) << json;
  EXPECT_NE(json.find("\"shinesAlong\": [-0, -1, -0]"), std::string::npos) << json;
}

}  // namespace
}  // namespace prism
