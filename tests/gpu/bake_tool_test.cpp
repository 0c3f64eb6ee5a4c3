// prism-bake as a user runs it: outputs on success, a named error and an untouched
// output folder on bad input.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "bake_outputs.hpp"
#include "gpu_fixture.hpp"
#include "image_diff.hpp"
#include "prism/image.hpp"
#include "prism/image/ktx2.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

test::ToolRun bake(const std::string& arguments) { return test::runTool(PRISM_BAKE_PATH, arguments); }

TEST(BakeTool, BakesTheDefaultSceneIntoEveryOutput) {
  const fs::path out = fs::path(test::testOutputDir()) / "bake_default";
  fs::remove_all(out);
  const test::ToolRun run =
      bake("--size 16 --irradiance-size 4 --samples 16 --validation --out " + out.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (const char* name : {"environment.exr", "specular.ktx2", "specular_mip0.exr", "specular_mip4.exr",
                           "irradiance.exr", "irradiance.ktx2", "sh9.json", "brdf_lut.exr", "bake.json"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  const auto chain = loadKtx2Cube(out / "specular.ktx2");
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_EQ(chain->size(), 5u) << "16, 8, 4, 2, 1";
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().filename().string().rfind(".prism-bake-staging", 0), 0u) << "staging left behind";
  // brdf_lut.exr: (A, B) and, in blue, the row's average albedo, falling with roughness.
  const auto lut = loadImage(out / "brdf_lut.exr");
  ASSERT_TRUE(lut.ok()) << lut.error().message;
  ASSERT_EQ(lut->width, 128u);
  const auto averageAlbedo = [&](uint32_t x, uint32_t y) { return lut->at(x, y)[2]; };
  EXPECT_EQ(averageAlbedo(0, 5), averageAlbedo(127, 5)) << "one value a row";
  EXPECT_GT(averageAlbedo(0, 0), 0.99f);
  EXPECT_LT(averageAlbedo(0, 127), 0.5f);
}

TEST(BakeTool, BadInputNamesTheFileAndWritesNothing) {
  const fs::path out = fs::path(test::testOutputDir()) / "bake_bad";
  fs::remove_all(out);
  test::ToolRun run = bake("--env /nonexistent/sky.hdr --out " + out.string());
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find("/nonexistent/sky.hdr: no such file"), std::string::npos) << run.output;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "no partial outputs";

  run = bake("--size 3");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find("--size 3: expected a whole number from 4 to 4096"), std::string::npos)
      << run.output;
  run = bake("--faces a.png,b.png");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find("--faces: expected 6 comma-separated files (px,nx,py,ny,pz,nz), got 2 items"),
            std::string::npos)
      << run.output;
  const fs::path oblong = fs::path(test::testOutputDir()) / "bake_oblong_ball.png";
  ASSERT_TRUE(writePng(oblong, ImageRgba32f::filled(16, 8, 1, 1, 1, 1)).ok());
  run = bake("--env " + oblong.string() + " --layout sphere --out " + out.string());
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find(oblong.string() + ": a sphere map must be square, this one is 16x8"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "no partial outputs";
  for (const char* probe : {"nan,0,0", "0,inf,0", "1,2"}) {
    run = bake(std::string("--probe ") + probe + " --out " + out.string());
    EXPECT_NE(run.exitCode, 0) << probe;
    EXPECT_NE(run.output.find(std::string("--probe ") + probe + ": expected three finite numbers X,Y,Z"),
              std::string::npos)
        << run.output;
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "no partial outputs";
  }
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

// bake.json stays valid JSON for any input path: a quote and a backslash in the file name
// are escaped, never written raw.
// Finding 15: a path that is not UTF-8 (any byte is a valid Linux path) made bake.json
// invalid JSON; its bytes are written as U+FFFD.
TEST(BakeTool, BakeJsonIsUtf8WhateverBytesTheInputPathHolds) {
  const fs::path dir = test::freshOutputDir("bake_json_utf8");
  const fs::path sky = dir / "sky\xff\xc3(\xe2\x82.exr";  // a lone byte, a bad continuation, a cut sequence
  ASSERT_TRUE(writeExr(sky, ImageRgba32f::filled(16, 8, 0.5f, 0.5f, 0.5f, 1.0f)).ok());
  const test::ToolRun run =
      bake("--env '" + sky.string() + "' --size 8 --irradiance-size 4 --samples 8 --out " +
           (dir / "out").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::string json = test::readText(dir / "out" / "bake.json");
  EXPECT_NE(json.find("sky\\ufffd\\ufffd(\\ufffd\\ufffd.exr"), std::string::npos) << json;
  for (const char c : json) EXPECT_LT(static_cast<unsigned char>(c), 0x80) << "a raw byte in: " << json;
}

TEST(BakeTool, EscapesTheInputPathInBakeJson) {
  const fs::path dir = test::freshOutputDir("bake_json_escape");
  const fs::path sky = dir / "sky\"quote\\back.exr";
  ASSERT_TRUE(writeExr(sky, ImageRgba32f::filled(16, 8, 0.5f, 0.5f, 0.5f, 1.0f)).ok());
  const fs::path out = dir / "out";
  // Single quotes: the shell passes the name through as it is.
  const test::ToolRun run =
      bake("--env '" + sky.string() + "' --size 8 --irradiance-size 4 --samples 8 --out " + out.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::string json = test::readText(out / "bake.json");
  EXPECT_NE(json.find("sky\\\"quote\\\\back.exr\""), std::string::npos) << json;
  EXPECT_EQ(json.find("sky\"quote"), std::string::npos) << "a raw quote ends the string early: " << json;
  // Every pass time has a key of its own (the source image's mip chain and the cube's once
  // shared "mipgen.1"...: a JSON reader kept only one of each).
  const size_t passes = json.find("\"gpuPassMs\"");
  ASSERT_NE(passes, std::string::npos) << json;
  const std::string times = json.substr(passes, json.find('}', passes) - passes);
  std::set<std::string> keys;
  size_t mipgen = 0;
  for (size_t at = times.find("{\"") + 1; at != std::string::npos && at < times.size();) {
    const size_t end = times.find('"', at + 1);
    const std::string key = times.substr(at + 1, end - at - 1);
    EXPECT_TRUE(keys.insert(key).second) << "repeated key " << key;
    mipgen += key.rfind("mipgen.", 0) == 0;
    at = times.find(", \"", end);
    if (at != std::string::npos) at += 2;
  }
  EXPECT_GT(mipgen, 4u) << times;
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

// Options that would be ignored or that contradict each other are errors naming both,
// each message saying what is actually wrong; nothing is baked or written.
TEST(BakeTool, ConflictingOrIgnoredOptionsAreErrorsNamingThem) {
  const fs::path dir = test::freshOutputDir("bake_conflicts");
  const fs::path sky = dir / "sky.exr", out = dir / "out", fifo = dir / "fifo.exr";
  ASSERT_TRUE(writeExr(sky, ImageRgba32f::filled(16, 8, 0.5f, 0.5f, 0.5f, 1.0f)).ok());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string faces = " --faces " + sky.string() + "," + sky.string() + "," + sky.string() + "," +
                            sky.string() + "," + sky.string() + "," + sky.string();
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {"--scene " + std::string(PRISM_TEST_DATA_DIR) + "/materials_scene.gltf --env " + sky.string(),
       "--scene and --env are two sources: pick one"},
      {faces + " --scene default", "--scene and --faces are two sources: pick one"},
      {"--env " + sky.string() + faces, "--env and --faces are two sources: pick one"},
      {"--layout sphere", "--layout goes with --env"},
      {"--probe 0,0,0 --env " + sky.string(), "--probe and --env do not go together"},
      {"--size 16" + faces, "--size and --faces do not go together: the faces' own size is the cube's"},
      {"--faces ,,,,,", "--faces: expected 6 comma-separated files (px,nx,py,ny,pz,nz), item 1 is empty"},
      {"--non-finite zero", "--non-finite goes with --env or --faces"},
      {"--asset-root " + dir.string(), "--asset-root goes with a glTF --scene"},
      {"--size 16 --size 32", "--size is given twice"},
      {"--env " + dir.string(), dir.string() + ": is a folder, not a file"},
      {"--env " + fifo.string(), fifo.string() + ": is a FIFO, not a regular file"},
      {"--out " + out.string() + " --bogus", "unknown argument '--bogus'"},
      {"--out " + out.string() + " --size", "--size needs a value"},
  };
  for (const Case& c : cases) {
    const test::ToolRun run =
        bake(c.arguments + (c.arguments.find("--out") == std::string::npos ? " --out " + out.string() : ""));
    EXPECT_NE(run.exitCode, 0) << c.arguments;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.arguments << " printed: " << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments << " left an output folder";
  }
}

}  // namespace
}  // namespace prism
