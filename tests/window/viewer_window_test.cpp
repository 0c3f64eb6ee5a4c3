// prism-viewer as a user runs it, in a window on a virtual X display (xvfb-run), with
// validation and synchronization validation on: its automation flags drive resize,
// minimise and the screenshot; what it shows is checked against a golden, against
// prism-render's picture of the same scene and camera, and against analytic cases.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <glm/vec3.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "image_diff.hpp"
#include "prism/image.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

// A screen larger than every window the tests open. xvfb-run -a takes the first free
// display from -n on; tests run two at a time, so each starts its search elsewhere.
// `environment`: variables for the viewer's process ("NAME=value ...").
test::ToolRun runViewer(const std::string& arguments, const std::string& environment = "") {
  const std::string display = std::to_string(100 + getpid() % 800);
  return test::runTool(environment + " xvfb-run -a -n " + display + " -s '-screen 0 1600x1000x24' " PRISM_VIEWER_PATH,
                       arguments);
}

ImageRgba32f load(const fs::path& path) {
  Result<ImageRgba32f> image = loadImage(path);
  EXPECT_TRUE(image.ok()) << path << ": " << (image.ok() ? "" : image.error().message);
  return image.ok() ? std::move(*image) : ImageRgba32f{};
}

glm::vec3 pixel(const ImageRgba32f& image, uint32_t x, uint32_t y) {
  const float* texel = &image.pixels[(size_t(y) * image.width + x) * 4];
  return {texel[0], texel[1], texel[2]};
}

// What a value in [0, 1] reads back as after the 8-bit sRGB swapchain and the PNG.
float displayed(float linear) { return srgbToLinear(std::round(linearToSrgb(linear) * 255.0f) / 255.0f); }

TEST(ViewerWindow, ADeterministicRunThroughAResizeAndAMinimiseIsValidationCleanAndMatchesItsGolden) {
  const fs::path dir = test::freshOutputDir("viewer_window/default");
  const fs::path shot = dir / "viewer.png";
  const test::ToolRun run = runViewer("--frames 120 --size 480x270 --resize-at 40 400x225 --minimize-at 80 "
                                      "--cube-size 64 --deterministic --validation --screenshot " + shot.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(run.output.find("validation"), std::string::npos) << run.output;
  // Frames 80-84 are minimised: no swapchain, nothing rendered.
  EXPECT_NE(run.output.find("115 frames rendered"), std::string::npos) << run.output;
  const ImageRgba32f image = load(shot);
  ASSERT_EQ(image.width, 400u);
  ASSERT_EQ(image.height, 225u);
  EXPECT_TRUE(test::matchesGolden(image, "viewer_default"));
}

TEST(ViewerWindow, WithTheUiHiddenItShowsWhatPrismRenderRendersOfTheSameSceneAndCamera) {
  const fs::path dir = test::freshOutputDir("viewer_window/classic");
  const test::ToolRun render =
      test::runTool(PRISM_RENDER_PATH, "--scene classic --size 480x270 --cube-size 64 --out " + (dir / "render.png").string());
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const ImageRgba32f expected = load(dir / "render.png");
  const test::ToolRun viewer = runViewer("--scene classic --size 480x270 --cube-size 64 --frames 3 --no-ui --validation "
                                         "--screenshot " + (dir / "viewer.png").string());
  ASSERT_EQ(viewer.exitCode, 0) << viewer.output;
  EXPECT_TRUE(test::matchesImage(load(dir / "viewer.png"), expected, "viewer_classic_vs_render"));

  // The same camera as a --camera-path keyframe (the showcase camera: from +Z 5.2 at the origin).
  const fs::path path = dir / "camera.path";
  std::ofstream(path) << "# frame, eye, target\n1 0 0 5.2 0 0 0\n";
  const test::ToolRun pathed = runViewer("--scene classic --size 480x270 --cube-size 64 --frames 3 --no-ui --validation --camera-path " +
                                         path.string() + " --screenshot " + (dir / "pathed.png").string());
  ASSERT_EQ(pathed.exitCode, 0) << pathed.output;
  EXPECT_TRUE(test::matchesImage(load(dir / "pathed.png"), expected, "viewer_camera_path_vs_render"));
}

// A photograph with a small sun (Debian's blender-data city.exr: the sun about 30,000x the
// sky's mean, a few slightly negative texels), its sun taken out into a light, through the
// viewer as through prism-render: the same picture, and the sun found.
TEST(ViewerWindow, APhotographedSkyWithItsSunExtractedLooksAsPrismRenderRendersIt) {
  const fs::path city = "/usr/share/blender/datafiles/studiolights/world/city.exr";
  ASSERT_TRUE(fs::exists(city)) << city << " is missing: third_party/install-deps.sh installs blender-data";
  const fs::path dir = test::freshOutputDir("viewer_window/city");
  const std::string scene = "--scene classic --env " + city.string() + " --extract-sun --size 480x270 --cube-size 64";
  const test::ToolRun render = test::runTool(PRISM_RENDER_PATH, scene + " --out " + (dir / "render.png").string());
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const test::ToolRun viewer = runViewer(scene + " --frames 3 --no-ui --validation --screenshot " +
                                         (dir / "viewer.png").string());
  ASSERT_EQ(viewer.exitCode, 0) << viewer.output;
  EXPECT_TRUE(test::matchesImage(load(dir / "viewer.png"), load(dir / "render.png"), "viewer_city_vs_render"));
}

// The classic scene's middle sphere sits at the origin, seen head on from +Z: at the
// centre of the picture its normal is +Z (within a pixel's tilt, an 8-bit step), left of
// it the normal turns to -X.
TEST(ViewerWindow, TheNormalsDebugViewShowsTheShadingNormal) {
  const fs::path dir = test::freshOutputDir("viewer_window/normals");
  const test::ToolRun run = runViewer("--scene classic --size 480x270 --cube-size 32 --frames 2 --no-ui --validation "
                                      "--debug-view normals --screenshot " + (dir / "normals.png").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const ImageRgba32f image = load(dir / "normals.png");
  ASSERT_EQ(image.width, 480u);
  const glm::vec3 centre = pixel(image, 240, 135);
  EXPECT_NEAR(centre.r, displayed(0.5f), 0.015f);
  EXPECT_NEAR(centre.g, displayed(0.5f), 0.015f);
  EXPECT_NEAR(centre.b, displayed(1.0f), 0.015f);
  const glm::vec3 left = pixel(image, 226, 135);  // on the sphere, left of its centre
  EXPECT_LT(left.r, displayed(0.45f));
  EXPECT_NEAR(left.g, displayed(0.5f), 0.015f);
}

// A constant environment's specular chain is that constant at every level, so every
// texel of the cross's six cells is; the six other cells of the 4 x 3 grid stay black.
TEST(ViewerWindow, TheSpecularCrossOfAConstantEnvironmentIsTheConstantOnSixCells) {
  const fs::path dir = test::freshOutputDir("viewer_window/cross");
  const fs::path env = dir / "constant.exr";
  ASSERT_TRUE(writeExr(env, ImageRgba32f::filled(64, 32, 0.25f, 0.25f, 0.25f), ExrPixelType::Float).ok());
  const test::ToolRun run =
      runViewer("--env " + env.string() + " --scene classic --cube-size 32 --size 400x300 --frames 2 --no-ui "
                "--validation --view specular-cross --cross-level 2 --tonemap none --screenshot " +
                (dir / "cross.png").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const ImageRgba32f image = load(dir / "cross.png");
  ASSERT_EQ(image.width, 400u);
  const auto cell = [&](int column, int row) { return pixel(image, uint32_t(50 + 100 * column), uint32_t(50 + 100 * row)); };
  for (const auto& [column, row] : {std::pair{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}})
    EXPECT_NEAR(cell(column, row).g, displayed(0.25f), 0.01f) << "cell " << column << ", " << row;
  for (const auto& [column, row] : {std::pair{0, 0}, {2, 0}, {3, 0}, {0, 2}, {2, 2}, {3, 2}})
    EXPECT_EQ(cell(column, row).g, 0.0f) << "cell " << column << ", " << row;
}

// An environment red on its left half (u < 1/2) and blue on its right: turned half a
// turn about +Y, what the +X face showed the -X face shows, and the other way round.
TEST(ViewerWindow, TurningTheEnvironmentHalfATurnSwapsTheCrossesOppositeFaces) {
  const fs::path dir = test::freshOutputDir("viewer_window/rotation");
  ImageRgba32f halves = ImageRgba32f::filled(64, 32, 0.0f, 0.0f, 0.0f);
  for (uint32_t y = 0; y < 32; ++y) {
    for (uint32_t x = 0; x < 64; ++x) halves.pixels[(size_t(y) * 64 + x) * 4 + (x < 32 ? 0 : 2)] = 0.5f;
  }
  const fs::path env = dir / "halves.exr";
  ASSERT_TRUE(writeExr(env, halves, ExrPixelType::Float).ok());
  const auto crossAt = [&](const char* degrees) {
    const fs::path shot = dir / (std::string("cross_") + degrees + ".png");
    const test::ToolRun run = runViewer("--env " + env.string() + " --env-rotation " + degrees +
                                        " --scene classic --cube-size 32 --size 400x300 --frames 2 --no-ui "
                                        "--validation --view specular-cross --tonemap none --screenshot " +
                                        shot.string());
    EXPECT_EQ(run.exitCode, 0) << run.output;
    return load(shot);
  };
  const ImageRgba32f turned0 = crossAt("0"), turned180 = crossAt("180");
  ASSERT_EQ(turned0.width, 400u);
  ASSERT_EQ(turned180.width, 400u);
  const glm::vec3 plusX0 = pixel(turned0, 250, 150), minusX0 = pixel(turned0, 50, 150);
  const glm::vec3 plusX180 = pixel(turned180, 250, 150), minusX180 = pixel(turned180, 50, 150);
  EXPECT_GT(std::abs(plusX0.r - minusX0.r), 0.1f) << "the halves face +X and -X";
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(plusX180[c], minusX0[c], 0.01f) << c;
    EXPECT_NEAR(minusX180[c], plusX0[c], 0.01f) << c;
  }
}

// The overlays are lines drawn with the UI: the tangent frames over the classic scene's
// spheres (their red tangents, green bitangents, blue normals), the live probes' influence
// boxes over the room. Each changes the picture where it draws, and only there.
TEST(ViewerWindow, TheTangentFrameAndInfluenceBoxOverlaysDrawOverThePicture) {
  const fs::path dir = test::freshOutputDir("viewer_window/overlays");
  const auto shot = [&](const std::string& name, const std::string& arguments) {
    const fs::path file = dir / (name + ".png");
    const test::ToolRun run = runViewer(arguments + " --no-graph-panel --size 480x270 --cube-size 32 --frames 2 "
                                        "--deterministic --validation --screenshot " + file.string());
    EXPECT_EQ(run.exitCode, 0) << run.output;
    return load(file);
  };
  // Pixels that differ by more than 0.1 in a channel, and how many of them lie in `rows`.
  const auto changed = [](const ImageRgba32f& a, const ImageRgba32f& b, uint32_t firstRow, uint32_t lastRow) {
    std::pair<uint32_t, uint32_t> count{0, 0};
    for (uint32_t y = 0; y < std::min(a.height, b.height); ++y) {
      for (uint32_t x = 0; x < std::min(a.width, b.width); ++x) {
        const glm::vec3 d = pixel(a, x, y) - pixel(b, x, y);
        if (std::max({std::abs(d.r), std::abs(d.g), std::abs(d.b)}) <= 0.1f) continue;
        ++count.first;
        if (y >= firstRow && y <= lastRow) ++count.second;
      }
    }
    return count;
  };
  const ImageRgba32f plain = shot("classic", "--scene classic");
  const ImageRgba32f frames = shot("classic_frames", "--scene classic --tangent-frames");
  ASSERT_EQ(plain.width, 480u);
  ASSERT_EQ(frames.width, 480u);
  // The spheres' row spans about a third of the picture's height about its middle.
  const auto [framed, inRow] = changed(plain, frames, 80, 190);
  EXPECT_GT(framed, 1000u);
  EXPECT_EQ(inRow, framed) << "tangent frames drawn away from the spheres";

  const ImageRgba32f room = shot("room", "--scene default");
  const ImageRgba32f boxes = shot("room_boxes", "--scene default --influence-boxes");
  EXPECT_GT(changed(room, boxes, 0, 269).first, 300u);
}

// The exit code the other tests rely on: with the layer's best-practices checks turned on
// (they warn about things Prism does on purpose), the messages are counted and fail the
// run, and it leaves no screenshot.
TEST(ViewerWindow, AValidationMessageFailsTheRun) {
  const fs::path shot = test::freshOutputDir("viewer_window/messages") / "shot.png";
  const test::ToolRun run =
      runViewer("--scene classic --cube-size 16 --size 160x90 --frames 2 --no-ui --validation --screenshot " +
                    shot.string(),
                "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT");
  EXPECT_NE(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("prism-viewer: validation: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(" validation messages"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(shot)) << "a failed run left its screenshot";
}

TEST(ViewerWindow, BadInputIsAnErrorNamingTheFileWithNoScreenshotLeft) {
  const fs::path dir = test::freshOutputDir("viewer_window/bad");
  const fs::path shot = dir / "shot.png";
  const fs::path corrupt = dir / "corrupt.hdr";
  std::ofstream(corrupt) << "#?RADIANCE\nnot an image";
  const fs::path constant = dir / "constant.exr";  // no sun in it
  ASSERT_TRUE(writeExr(constant, ImageRgba32f::filled(64, 32, 1.0f, 1.0f, 1.0f), ExrPixelType::Float).ok());
  const fs::path badPath = dir / "bad.path";
  std::ofstream(badPath) << "1 0 0 5\n";
  const fs::path fifo = dir / "path.fifo";  // issue 29, finding 26: it blocked the viewer forever
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const struct {
    std::string arguments, named;
  } cases[] = {
      {"--scene " + (dir / "missing.gltf").string(), "missing.gltf"},
      {"--env " + corrupt.string(), "corrupt.hdr"},
      {"--camera-path " + badPath.string(), "bad.path:1"},
      {"--camera-path " + fifo.string(), fifo.string() + ": is a FIFO, not a regular file"},
      {"--scene classic --camera nowhere", "nowhere"},
      {"--size 0x10", "--size"},
      {"--resize-at 5", "--resize-at"},
      {"--env " + constant.string() + " --extract-sun", "--extract-sun"},
  };
  for (const auto& c : cases) {
    const test::ToolRun run = runViewer(c.arguments + " --frames 2 --no-ui --screenshot " + shot.string());
    EXPECT_NE(run.exitCode, 0) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << c.arguments << "\n" << run.output;
    EXPECT_FALSE(fs::exists(shot)) << c.arguments;
  }
}

}  // namespace
}  // namespace prism
