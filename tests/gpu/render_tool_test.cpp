// prism-render as a user runs it: a PNG of the showcase, linear radiance in an EXR with
// --tonemap none, an equirect environment; and on bad input a named error, a non-zero
// exit and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gltf_writer.hpp"
#include "image_diff.hpp"
#include "prism/image.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

test::ToolRun render(const std::string& arguments) { return test::runTool(PRISM_RENDER_PATH, arguments); }

fs::path outputPath(const std::string& name) {
  const fs::path dir = fs::path(test::testOutputDir()) / "render_tool";
  fs::create_directories(dir);
  std::error_code ignored;  // a name too long for the folder is a test case
  fs::remove(dir / name, ignored);
  return dir / name;
}

TEST(RenderTool, RendersTheShowcaseToPngAndLinearExr) {
  const fs::path png = outputPath("showcase.png");
  test::ToolRun run = render("--size 64x36 --cube-size 16 --validation --out " + png.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  auto image = loadImage(png);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 64u);
  EXPECT_EQ(image->height, 36u);

  const fs::path exr = outputPath("showcase.exr");
  run = render("--size 48x32 --cube-size 16 --tonemap none --exposure 1 --validation --out " + exr.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  image = loadImage(exr);
  ASSERT_TRUE(image.ok()) << image.error().message;
  float brightest = 0.0f;
  for (size_t i = 0; i < image->pixels.size(); ++i) {
    if (i % 4 != 3) brightest = std::max(brightest, image->pixels[i]);
  }
  EXPECT_GT(brightest, 1.0f) << "linear radiance x 2^EV is not clamped to the display range";
}

TEST(RenderTool, RendersWithAnEquirectEnvironmentAndALookAtCamera) {
  const fs::path sky = outputPath("sky.exr");
  ImageRgba32f equirect = ImageRgba32f::filled(32, 16, 0.2f, 0.3f, 0.5f);
  for (uint32_t x = 0; x < 32; ++x) equirect.at(x, 2)[0] = 4.0f;
  ASSERT_TRUE(writeExr(sky, equirect).ok());
  const fs::path out = outputPath("equirect.png");
  const test::ToolRun run = render(
      "--env " + sky.string() + " --look-from 0,1,6 --look-at 0,0,0 --fov 50 " +
      "--size 40x30 --cube-size 16 --diffuse cube --tonemap reinhard --validation --out " + out.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(RenderTool, RendersAGltfSceneFromItsCameraAndTheClassicSceneLitByItself) {
  const fs::path gltf = outputPath("gltf.png");
  test::ToolRun run =
      render(std::string("--scene ") + PRISM_TEST_DATA_DIR + "/materials_scene.gltf --camera view " +
             "--size 48x27 --cube-size 16 --msaa 4 --validation --out " + gltf.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(gltf));
  const fs::path classic = outputPath("classic.png");
  run = render("--scene classic --probe-from-scene 0,0,3 --size 48x16 --cube-size 16 --validation --out " +
               classic.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(classic));
}

// A PNG whose header claims 65535 x 65535 (a signature, IHDR and IEND, no pixels).
fs::path writeHugePngHeader(const fs::path& path) {
  const unsigned char bytes[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0,   0, 0,    13,
                                 'I',  'H', 'D', 'R', 0,    0,    0xFF, 0xFF, 0,   0, 0xFF, 0xFF,
                                 8,    2,   0,   0,   0,    0,    0,    0,    0,   0, 0,    0,
                                 0,    'I', 'E', 'N', 'D',  0xAE, 0x42, 0x60, 0x82};
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof(bytes));
  return path;
}

TEST(RenderTool, BadInputNamesTheProblemAndWritesNothing) {
  const fs::path out = outputPath("bad.png");
  const fs::path hugePng = writeHugePngHeader(outputPath("huge_header.png"));
  // A sphere that requires an extension Prism does not implement (issue 29, finding 6).
  const fs::path draco = outputPath("draco.gltf");
  ASSERT_TRUE(test::writeSphereGltf(
      draco,
      {.segments = 8, .rings = 4, .moreJson = R"("extensionsRequired": ["KHR_draco_mesh_compression"])"}));
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {"--env /nonexistent/sky.hdr", "/nonexistent/sky.hdr: no such file"},
      {"--scene /nonexistent/scene.gltf", "/nonexistent/scene.gltf: no such file"},
      {"--size 0x5", "--size 0x5: expected WxH"},
      {"--tonemap filmic", "--tonemap filmic: expected none, aces, reinhard or neutral"},
      {"--tonemap none", "--tonemap none writes linear radiance: use an .exr output"},
      {"--camera nope", "--camera nope: the scene has no such camera (it has showcase)"},
      {"--look-from 0,0,1", "--look-from and --look-at go together"},
      {"--look-from 0,0,nan --look-at 0,0,0", "--look-from 0,0,nan: expected three finite numbers"},
      {"--exposure 1000", "--exposure 1000: expected a number from"},
      {"--box 1,1,1 0,0,0", "--box: the first corner must be below the second"},
      {"--diffuse fuzzy", "--diffuse fuzzy: expected sh9 or cube"},
      {"--msaa 8", "--msaa 8: expected 1 or 4"},
      {"--env /nonexistent/sky.hdr --probe-from-scene 0,0,0", "--env and --probe-from-scene are two probes"},
      {"--frobnicate 1", "unknown argument '--frobnicate'"},
      {"--size 4294967297x1", "--size 4294967297x1: expected WxH, 1 to 16384 a side"},
      {"--layout sphere", "--layout goes with --env"},
      {"--non-finite zero", "--non-finite goes with --env"},
      {"--asset-root /tmp", "--asset-root goes with a glTF --scene"},
      {"--exposure 1 --exposure 2", "--exposure is given twice"},
      {"--env " + out.parent_path().string(), out.parent_path().string() + ": is a folder, not a file"},
      {"--env " + hugePng.string(), hugePng.string() + ": PNG header claims 65535x65535 pixels"},
      // Issue 29: an I/O error reading (it aborted), an empty asset root (it aborted), a
      // required extension (it was ignored).
      {"--env /proc/self/mem", "/proc/self/mem: read failed"},
      {"--scene " + draco.string() + " --asset-root ''", "the allowed root (--asset-root) is an empty path"},
      {"--scene " + draco.string(), "requires the extension KHR_draco_mesh_compression"},
  };
  for (const Case& c : cases) {
    const test::ToolRun run = render(c.arguments + " --size 16x16 --cube-size 8 --out " + out.string());
    EXPECT_NE(run.exitCode, 0) << c.arguments;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.arguments << " printed: " << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments << " left an output file";
  }
  const test::ToolRun jpeg = render("--out " + outputPath("frame.jpg").string());
  EXPECT_NE(jpeg.exitCode, 0);
  EXPECT_NE(jpeg.output.find("expected a .exr or .png file"), std::string::npos) << jpeg.output;
  const test::ToolRun last = render("--out " + out.string() + " --bogus");
  EXPECT_NE(last.exitCode, 0);
  EXPECT_NE(last.output.find("unknown argument '--bogus'"), std::string::npos) << last.output;
  // Finding 14: a name too long for the folder is refused before the render, not after.
  const fs::path tooLong = outputPath(std::string(300, 'n') + ".png");
  const test::ToolRun longName = render("--size 16x16 --out " + tooLong.string());
  EXPECT_NE(longName.exitCode, 0);
  EXPECT_NE(longName.output.find("its name is longer than the 255 bytes the folder allows"),
            std::string::npos)
      << longName.output;
  EXPECT_EQ(longName.output.find("llvmpipe"), std::string::npos)
      << "refused only after the work: " << longName.output;
  const test::ToolRun missing = render("--size 16x16");
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.output.find("--out FILE.exr|FILE.png is required"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

TEST(RenderTool, GltfUrisOutsideTheirFolderAreRefusedUnlessAnAssetRootAllowsThem) {
  // Before, a buffer uri of ../secret/buf.bin was read and rendered (exit 0).
  const fs::path top = fs::path(test::testOutputDir()) / "render_tool" / "confined";
  fs::remove_all(top);
  fs::create_directories(top / "asset");
  fs::create_directories(top / "secret");
  ASSERT_TRUE(test::writeSphereGltf(top / "secret" / "buf.gltf", {.segments = 16, .rings = 8}));
  std::ofstream(top / "asset" / "scene.gltf") << [&] {
    std::ifstream in(top / "secret" / "buf.gltf");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string uri = R"("uri": "buf.bin")";
    text.replace(text.find(uri), uri.size(), R"("uri": "../secret/buf.bin")");
    return text;
  }();
  const fs::path out = outputPath("confined.png");
  const std::string arguments = "--scene " + (top / "asset" / "scene.gltf").string() +
                                " --size 32x32 --cube-size 16 --validation --out " + out.string();
  test::ToolRun run = render(arguments);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find("../secret/buf.bin"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("leads outside"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
  run = render(arguments + " --asset-root " + top.string());
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(RenderTool, AFileSizeLimitIsANamedErrorAndLeavesNoTemporary) {
  // Before: killed by SIGXFSZ with nothing said, the temporary left behind.
  const fs::path dir = test::freshOutputDir("render_tool/file_size_limit");
  const fs::path out = dir / "big.exr";
  const test::ToolRun run =
      test::runTool("ulimit -f 10; " + std::string(PRISM_RENDER_PATH),
                    "--size 256x256 --cube-size 16 --tonemap none --validation --out " + out.string());
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find(out.string() + ": cannot write"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("File too large"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::is_empty(dir)) << "no output, no temporary";
}

// Findings 11, 12, 14: the render's temporary is an unnamed file until the moment it is
// renamed into place (nothing to swap a symlink into, nothing left by a kill mid-write); a
// kill in the instant between naming and renaming leaves one, which the next write into
// the folder removes (its writer's lock is gone); and a 250-byte name, which passed
// NAME_MAX once ".<name>.prism-tmp-XXXXXX" was added to it, is written.
TEST(RenderTool, NoTemporaryOutlivesAKilledRenderAndLongNamesAreWritten) {
  const fs::path dir = fs::path(test::testOutputDir()) / "render_tool" / "temporaries";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto temporaries = [&] {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir))
      count += entry.path().filename().string().find("prism-tmp") != std::string::npos;
    return count;
  };
  const std::string kill = "LD_PRELOAD=" + std::string(PRISM_KILL_AT_RENAME) +
                           " PRISM_KILL_AT_RENAME=1 ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0 ";
  test::ToolRun run =
      test::runTool(kill + PRISM_RENDER_PATH, "--size 16x16 --cube-size 8 --out " + (dir / "a.png").string());
  EXPECT_NE(run.exitCode, 0) << run.output;
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  EXPECT_EQ(temporaries(), 1) << "killed between naming and renaming: one temporary, unlocked";
  std::ofstream(dir / ".old.png.prism-tmp-AbCdEf") << "an older version's, killed mid-write";
  const fs::path longName = dir / (std::string(246, 'n') + ".png");  // 250 bytes
  run = render("--size 16x16 --cube-size 8 --out " + longName.string());
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(longName));
  EXPECT_EQ(temporaries(), 0) << "the dead temporaries were not removed";
}

// Finding 25: under `ulimit -v` the tools aborted (bad_alloc, a thread that could not
// start) or lavapipe crashed in pipeline creation. Below the measured minimum the context
// is refused by name; at it, a frame renders.
TEST(RenderTool, AnAddressSpaceBelowTheMeasuredMinimumIsRefusedByName) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves its shadow memory: no address-space limit applies";
#else
  const fs::path out = outputPath("limited.png");
  test::ToolRun run = test::runTool("ulimit -v 600000; " + std::string(PRISM_RENDER_PATH),
                                    "--size 16x16 --cube-size 8 --out " + out.string());
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(
      run.output.find("the address-space limit (RLIMIT_AS, ulimit -v) is 585 MiB; a headless Prism context "
                      "needs at least 1024 MiB"),
      std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out));
  run = test::runTool("ulimit -v 1200000; " + std::string(PRISM_RENDER_PATH),
                      "--size 16x16 --cube-size 8 --out " + out.string());
  EXPECT_EQ(run.exitCode, 0) << run.output;
#endif
}

}  // namespace
}  // namespace prism
