// The sun as a light through the tools, as a user runs them: prism-render of the showcase
// lit by a sky with a known disc sun, once from the whole environment and once with
// --extract-sun (the residual probe plus the sun as a disc light), must agree on the
// spheres; prism-bake --extract-sun writes sun.json beside the residual's bake.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "bake_outputs.hpp"
#include "forward_scenes.hpp"
#include "image_diff.hpp"
#include "math/luminance.hpp"
#include "prism/image.hpp"
#include "prism/scene/showcase_scene.hpp"
#include "sun_sky.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;
using math::luminance;

const test::DiscSun kSun = test::daylightSun();
constexpr uint32_t kWidth = 320, kHeight = 180;

// Mean luminance of a 5 x 5 block at the centre of each showcase sphere (the rows: gold
// over roughness 0..1, red plastic over roughness 0..1, then the transmissive row).
std::vector<double> sphereCentres(const ImageRgba32f& image) {
  const scene::Scene showcase = scene::showcaseScene();
  const math::ViewCamera camera = showcase.cameras.front().viewCamera(float(kWidth) / kHeight);
  std::vector<double> means;
  for (const scene::Primitive& sphere : showcase.meshes.front().primitives) {
    glm::vec3 centre(0.0f);
    for (uint32_t i = sphere.firstIndex; i < sphere.firstIndex + sphere.indexCount; ++i)
      centre += showcase.vertices[showcase.indices[i]].position;
    centre /= float(sphere.indexCount);
    const glm::vec2 pixel = test::projectToPixel(camera, centre, kWidth, kHeight);
    double sum = 0.0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        sum += luminance(image.at(uint32_t(pixel.x) + dx, uint32_t(pixel.y) + dy));
    means.push_back(sum / 25.0);
  }
  return means;
}

// The same prism-render view of a sky with kSun, from the whole environment and with
// --extract-sun: (whole, split), linear radiance.
struct WholeAndSplit {
  ImageRgba32f whole, split;
};
void renderWholeAndSplit(const char* name, const std::string& view, WholeAndSplit& images) {
  const fs::path dir = test::freshOutputDir(name);
  const fs::path sky = dir / "sun_sky.exr";
  ASSERT_TRUE(writeExr(sky, test::sunSky(1024, kSun), ExrPixelType::Float).ok());
  const std::string common =
      "--env " + sky.string() + " --scene default " + view + " --cube-size 256 --tonemap none --validation";
  const test::ToolRun whole =
      test::runTool(PRISM_RENDER_PATH, common + " --out " + (dir / "whole.exr").string());
  ASSERT_EQ(whole.exitCode, 0) << whole.output;
  const test::ToolRun split =
      test::runTool(PRISM_RENDER_PATH, common + " --extract-sun --out " + (dir / "split.exr").string());
  ASSERT_EQ(split.exitCode, 0) << split.output;
  auto wholeImage = loadImage(dir / "whole.exr");
  auto splitImage = loadImage(dir / "split.exr");
  ASSERT_TRUE(wholeImage.ok() && splitImage.ok());
  images = {std::move(*wholeImage), std::move(*splitImage)};
}

TEST(SunRenderTool, ResidualProbePlusTheSunLightsLikeTheWholeEnvironment) {
  WholeAndSplit images;
  ASSERT_NO_FATAL_FAILURE(renderWholeAndSplit(
      "sun_render", "--size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) + " --diffuse cube",
      images));
  const std::vector<double> a = sphereCentres(images.whole), b = sphereCentres(images.split);
  std::printf("sphere centres, split / whole:");
  for (size_t i = 0; i < a.size(); ++i) std::printf(" %.4f", b[i] / a[i]);
  std::printf("\n");
  // Smooth spheres (gold and red plastic at roughness 0.25) and rough ones (red plastic
  // at 0.75 and 1). Rough gold differs by the split sum's own error: at the sphere's centre
  // the sun is 60 degrees off the lobe's axis, where the probe path weighs the lobe by D n.l
  // alone and the light by D, the visibility and Fresnel (gold at 0.5 and 0.75: the sun
  // as a light is 23% brighter than the same sun in the probe).
  for (const size_t sphere : {1u, 6u, 8u, 9u})
    EXPECT_NEAR(b[sphere] / a[sphere], 1.0, 0.02) << "sphere " << sphere;
}

// Looking at the sun: with --extract-sun the skybox draws the sun's disc back, so the sky
// shows what the whole environment shows, on the disc and off it.
TEST(SunRenderTool, TheSkyShowsTheExtractedSunsDisc) {
  const glm::vec3 at = glm::vec3(0.0f, 0.0f, 6.0f) + 10.0f * kSun.direction;
  WholeAndSplit images;
  ASSERT_NO_FATAL_FAILURE(renderWholeAndSplit("sun_sky_view",
                                              "--size 65x65 --fov 10 --look-from 0,0,6 --look-at " +
                                                  std::to_string(at.x) + "," + std::to_string(at.y) + "," +
                                                  std::to_string(at.z),
                                              images));
  const ImageRgba32f &reference = images.whole, &got = images.split;
  const double onDisc = luminance(got.at(32, 32)) / luminance(reference.at(32, 32));
  const double offDisc = luminance(got.at(4, 4)) / luminance(reference.at(4, 4));
  std::printf("sky, split / whole: on the disc %.4f, off it %.4f\n", onDisc, offDisc);
  EXPECT_GT(luminance(reference.at(32, 32)), 100.0 * luminance(reference.at(4, 4)))
      << "the view holds the sun";
  EXPECT_NEAR(onDisc, 1.0, 0.03);
  EXPECT_NEAR(offDisc, 1.0, 0.01);
}

TEST(SunRenderTool, BakeWritesSunJsonAndTheResidualsBake) {
  const fs::path dir = test::freshOutputDir("sun_bake");
  const fs::path sky = dir / "sun_sky.exr";
  ASSERT_TRUE(writeExr(sky, test::sunSky(512, kSun), ExrPixelType::Float).ok());
  const test::ToolRun run = test::runTool(
      PRISM_BAKE_PATH, "--env " + sky.string() + " --size 64 --samples 64 --extract-sun --validation --out " +
                           (dir / "bake").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::string json = test::readText(dir / "bake" / "sun.json");
  EXPECT_NE(json.find("\"KHR_lights_punctual\""), std::string::npos) << json;
  const std::string manifest = test::readText(dir / "bake" / "bake.json");
  EXPECT_NE(manifest.find("sun.json"), std::string::npos) << manifest;

  const test::ToolRun overcast = test::runTool(
      PRISM_BAKE_PATH, "--env " + sky.string() + " --size 64 --extract-sun --faces a,b,c,d,e,f --out " +
                           (dir / "bad").string());
  EXPECT_NE(overcast.exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// The photographs through prism-bake: city's small sun (30,000x its mean) is found and
// taken out; courtyard (soft daylight) has none, which is an error naming the file and
// why, and no bake folder is made.
TEST(SunRenderTool, FindsCitysSunAndNamesWhyCourtyardHasNone) {
  const fs::path worlds = "/usr/share/blender/datafiles/studiolights/world";
  const fs::path dir = test::freshOutputDir("sun_photos");
  const test::ToolRun city =
      test::runTool(PRISM_BAKE_PATH, "--env " + (worlds / "city.exr").string() +
                                         " --size 64 --samples 32 --extract-sun --validation --out " +
                                         (dir / "city").string());
  ASSERT_EQ(city.exitCode, 0) << city.output;
  const std::string json = test::readText(dir / "city" / "sun.json");
  const size_t share = json.find("\"energyShare\": ");
  ASSERT_NE(share, std::string::npos) << json;
  const double energyShare = std::stod(json.substr(share + 15));
  std::printf("city.exr: the sun holds %.1f%% of the energy\n", 100.0 * energyShare);
  EXPECT_GT(energyShare, 0.15) << json;
  EXPECT_LT(energyShare, 0.35) << json;

  const fs::path courtyard = worlds / "courtyard.exr";
  const test::ToolRun none =
      test::runTool(PRISM_BAKE_PATH, "--env " + courtyard.string() + " --size 64 --extract-sun --out " +
                                         (dir / "courtyard").string());
  EXPECT_NE(none.exitCode, 0);
  EXPECT_NE(none.output.find(courtyard.string() + ": no sun"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(dir / "courtyard"));
}

}  // namespace
}  // namespace prism
