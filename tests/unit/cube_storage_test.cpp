// The 65,504 rule for runtime cubes (ibl/cube_storage.hpp): what fits half as it is, what
// a lower scale makes fit, what is refused by name, and the irradiance a probe holds
// counted as well as its brightest texel.
#include "prism/ibl/cube_storage.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <numbers>

#include "prism/image/sun_extraction.hpp"

namespace prism {
namespace {

using ibl::CubeStorage;
using ibl::Overrange;

// A sky of `sky` with a square sun of `sun` (4x4 texels) above the horizon.
ImageRgba32f skyWithSun(float sky, float sun) {
  ImageRgba32f image = ImageRgba32f::filled(256, 128, sky, sky, sky);
  for (uint32_t y = 30; y < 34; ++y)
    for (uint32_t x = 100; x < 104; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = sun;
  return image;
}

TEST(CubeStorage, ASkyThatFitsIsStoredAsAsked) {
  const ImageRgba32f sky = ImageRgba32f::filled(64, 32, 2.0f, 1.0f, 0.5f);
  // A constant sky's irradiance is pi x its radiance: the brightest value the probe holds.
  EXPECT_NEAR(ibl::brightestProbeValue(sky), 2.0 * std::numbers::pi, 1e-3);
  auto storage = ibl::fitCubeStorage(sky, {VK_FORMAT_R16G16B16A16_SFLOAT, 4.0f}, "sky.exr");
  ASSERT_TRUE(storage.ok()) << storage.error().message;
  EXPECT_EQ(storage->scale, 4.0f);
  EXPECT_EQ(storage->largest(), CubeStorage::kHalfMax);
}

TEST(CubeStorage, IrradiancePastHalfIsRefusedEvenWhenEveryTexelFits) {
  // 30,000 fits half, its irradiance (pi x 30,000) does not.
  const ImageRgba32f bright = ImageRgba32f::filled(64, 32, 30000.0f, 30000.0f, 30000.0f);
  auto storage = ibl::fitCubeStorage(bright, {}, "bright.exr");
  ASSERT_FALSE(storage.ok());
  EXPECT_NE(storage.error().message.find("bright.exr: its probe reaches 9.425e+04"), std::string::npos)
      << storage.error().message;
}

TEST(CubeStorage, ASunPastHalfIsRefusedNamingTheChoices) {
  const ImageRgba32f sky = skyWithSun(1.0f, 2.0e5f);
  auto storage = ibl::fitCubeStorage(sky, {}, "noon.exr");
  ASSERT_FALSE(storage.ok());
  const std::string& message = storage.error().message;
  EXPECT_NE(message.find("noon.exr: its probe reaches 2e+05"), std::string::npos) << message;
  EXPECT_NE(message.find("past the cube format's largest value 6.55e+04"), std::string::npos) << message;
  EXPECT_NE(message.find("extractSun"), std::string::npos) << message;
  EXPECT_NE(message.find("store it at scale 0.3275 or less"), std::string::npos) << message;
}

TEST(CubeStorage, RescaleLowersTheScaleUntilTheSunFits) {
  const ImageRgba32f sky = skyWithSun(1.0f, 2.0e5f);
  auto storage =
      ibl::fitCubeStorage(sky, {VK_FORMAT_R16G16B16A16_SFLOAT, 2.0f}, "noon.exr", Overrange::Rescale);
  ASSERT_TRUE(storage.ok()) << storage.error().message;
  EXPECT_LE(2.0e5f * storage->scale, CubeStorage::kHalfMax);
  EXPECT_GT(2.0e5f * storage->scale, 0.999f * CubeStorage::kHalfMax);
}

TEST(CubeStorage, RescaleRefusesWhereTheSkyWouldFallIntoSubnormals) {
  // A 1e9 sun over a sky of 1: a scale that fits it leaves the sky at 6.5e-5.
  auto storage = ibl::fitCubeStorage(skyWithSun(1.0f, 1.0e9f), {}, "blinding.exr", Overrange::Rescale);
  ASSERT_FALSE(storage.ok());
  EXPECT_NE(storage.error().message.find("subnormals"), std::string::npos) << storage.error().message;
}

TEST(CubeStorage, TheSunTakenOutFitsHalfAtScaleOne) {
  ImageRgba32f sky = skyWithSun(1.0f, 2.0e5f);
  auto sun = extractSun(sky, "noon.exr");
  ASSERT_TRUE(sun.ok()) << sun.error().message;
  auto storage = ibl::fitCubeStorage(sky, {}, "noon.exr");
  ASSERT_TRUE(storage.ok()) << storage.error().message;
  EXPECT_EQ(storage->scale, 1.0f);
}

TEST(CubeStorage, Float32HoldsAnyFiniteSun) {
  auto storage = ibl::fitCubeStorage(skyWithSun(1.0f, 1.0e30f), CubeStorage::float32(), "sun.exr");
  ASSERT_TRUE(storage.ok()) << storage.error().message;
  EXPECT_EQ(storage->largest(), FLT_MAX);
}

TEST(CubeStorage, FormatsAndScalesItCannotUseAreRefused) {
  const CubeStorage packed{VK_FORMAT_B10G11R11_UFLOAT_PACK32, 1.0f},
      zero{VK_FORMAT_R16G16B16A16_SFLOAT, 0.0f}, infinite{VK_FORMAT_R16G16B16A16_SFLOAT, INFINITY};
  EXPECT_NE(packed.problem(), "");
  EXPECT_NE(zero.problem(), "");
  EXPECT_NE(infinite.problem(), "");
  EXPECT_EQ(CubeStorage{}.problem(), "");
  auto storage =
      ibl::fitCubeStorage(ImageRgba32f::filled(8, 4, 1, 1, 1), {VK_FORMAT_R8G8B8A8_UNORM, 1.0f}, "x.exr");
  ASSERT_FALSE(storage.ok());
  EXPECT_NE(storage.error().message.find("x.exr: a runtime cube is"), std::string::npos)
      << storage.error().message;
}

}  // namespace
}  // namespace prism
