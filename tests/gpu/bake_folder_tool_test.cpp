// prism-bake's output folder shows exactly one bake's files, the old set or the new one
// whatever happens (bake_folder.hpp): a smaller bake leaves no stale levels or sun.json,
// concurrent bakes leave one complete set, a kill at any rename leaves one complete set,
// sets of runs that are gone are removed but a locked one stays (whatever its PID), an
// older version's bake is adopted, and a file-size limit is a named error that leaves
// the folder as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "bake_outputs.hpp"
#include "image_diff.hpp"
#include "prism/image.hpp"
#include "prism/image/ktx2.hpp"
#include "tool_run.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFast = " --irradiance-size 4 --samples 16 --validation";

fs::path freshDir(const std::string& name) { return test::freshOutputDir(fs::path("bake_folder") / name); }

test::ToolRun bake(const fs::path& out, uint32_t size, const std::string& prefix = "") {
  return test::runTool(prefix + PRISM_BAKE_PATH,
                       "--size " + std::to_string(size) + kFast + " --out " + out.string());
}

// What a reader of DIR finds: the names that open (a link to an output the current set
// lacks opens nothing), less the bake's own bookkeeping folder.
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name != ".prism-bake" && fs::exists(entry.path())) names.insert(name);
  }
  return names;
}

// The sets in DIR/.prism-bake/sets (lock files aside).
std::set<std::string> sets(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir / ".prism-bake" / "sets"))
    if (entry.is_directory()) names.insert(entry.path().filename().string());
  return names;
}

// The files bake.json lists.
std::set<std::string> manifest(const fs::path& dir) {
  const std::string text = test::readText(dir / "bake.json");
  const size_t at = text.find("\"files\"");
  EXPECT_NE(at, std::string::npos) << text;
  std::set<std::string> files;
  const std::regex name("\"([^\"]+)\"");
  const std::string list = text.substr(at + 7, text.find(']', at) - at - 7);
  for (auto it = std::sregex_iterator(list.begin(), list.end(), name); it != std::sregex_iterator(); ++it)
    files.insert((*it)[1]);
  return files;
}

// The folder holds one bake of `size`: exactly the manifest's files (besides `others`),
// its levels and size agreeing.
void expectOneBake(const fs::path& dir, uint32_t size, const std::set<std::string>& others = {}) {
  std::set<std::string> expected = manifest(dir);
  expected.insert(others.begin(), others.end());
  EXPECT_EQ(entries(dir), expected);
  const auto chain = loadKtx2Cube(dir / "specular.ktx2");
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_EQ((*chain)[0].size, size);
  for (size_t level = 0; level < 16; ++level) {
    EXPECT_EQ(fs::exists(dir / ("specular_mip" + std::to_string(level) + ".exr")), level < chain->size())
        << "level " << level;
  }
  EXPECT_NE(test::readText(dir / "bake.json").find("\"size\": " + std::to_string(size)), std::string::npos);
}

TEST(BakeFolderTool, ASmallerBakeLeavesNoStaleLevelsAndOtherFilesAlone) {
  // Before, specular_mip5 of a 32 bake stayed beside a new 16 bake.
  const fs::path dir = freshDir("smaller");
  ASSERT_EQ(bake(dir, 32).exitCode, 0);
  EXPECT_TRUE(fs::exists(dir / "specular_mip5.exr"));
  std::ofstream(dir / "showcase.png") << "a render beside the bake";
  const test::ToolRun run = bake(dir, 16);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  expectOneBake(dir, 16, {"showcase.png"});
}

TEST(BakeFolderTool, SetsOfRunsThatAreGoneAreRemovedButALockedOneStays) {
  const fs::path dir = freshDir("stale_staging");
  ASSERT_EQ(bake(dir, 16).exitCode, 0);
  const fs::path setsDir = dir / ".prism-bake" / "sets";
  fs::create_directories(setsDir / "set-dead00");  // a killed run's: no lock held
  std::ofstream(setsDir / "set-dead00" / "environment.exr") << "half written";
  // A run in another PID namespace: its lock is held (here by flock(1)) whatever its PID.
  // Before, liveness was a PID check, and such a run's staging was deleted as dead.
  fs::create_directories(setsDir / "set-other0");
  std::ofstream(setsDir / "set-other0.lock") << "";
  const fs::path held = dir.parent_path() / "stale_staging.held";
  fs::remove(held);
  const std::string holder = "flock " + (setsDir / "set-other0.lock").string() + " sh -c 'touch " +
                             held.string() + "; sleep 30' > /dev/null 2>&1 &";
  ASSERT_EQ(std::system(holder.c_str()), 0);
  for (int i = 0; i < 100 && !fs::exists(held); ++i) ::usleep(50000);
  ASSERT_TRUE(fs::exists(held)) << "flock(1) did not take the lock";
  fs::create_directories(dir / ".prism-bake-staging-999999999-abcdef");  // an older version's, dead
  fs::create_directories(dir / ".prism-bake-staging");                   // its fixed name
  ASSERT_EQ(bake(dir, 16).exitCode, 0);
  EXPECT_FALSE(fs::exists(setsDir / "set-dead00"));
  EXPECT_TRUE(fs::exists(setsDir / "set-other0")) << "a locked set was removed";
  EXPECT_FALSE(fs::exists(dir / ".prism-bake-staging-999999999-abcdef"));
  EXPECT_FALSE(fs::exists(dir / ".prism-bake-staging"));
  EXPECT_EQ(sets(dir).size(), 2u) << "the current set and the locked one";
  std::system(("pkill -f 'set-other0.lock' > /dev/null 2>&1"));
  expectOneBake(dir, 16);
}

TEST(BakeFolderTool, ConcurrentBakesLeaveOneCompleteSet) {
  // Before, two bakes shared one staging folder: in 1 of 8 runs the folder held a mix.
  const fs::path dir = freshDir("concurrent");
  std::string script;
  for (int i = 0; i < 4; ++i) {
    script += "(" + std::string(PRISM_BAKE_PATH) + " --size " + (i % 2 ? "32" : "16") + kFast + " --out " +
              dir.string() + " > " +
              (dir.parent_path() / ("concurrent" + std::to_string(i) + ".log")).string() +
              " 2>&1; echo $? > " +
              (dir.parent_path() / ("concurrent" + std::to_string(i) + ".rc")).string() + ") & ";
  }
  const test::ToolRun run = test::runTool("sh -c '" + script + "wait'", "");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(test::readText(dir.parent_path() / ("concurrent" + std::to_string(i) + ".rc")), "0\n")
        << test::readText(dir.parent_path() / ("concurrent" + std::to_string(i) + ".log"));
  }
  const std::string json = test::readText(dir / "bake.json");
  expectOneBake(dir, json.find("\"size\": 32") != std::string::npos ? 32 : 16);
}

TEST(BakeFolderTool, AKillAtAnyRenameLeavesTheOldSetOrTheNewOneWhole) {
  // Before: SIGKILL in the commit's rename loop left no bake.json and a mix of old and new
  // files (the old bake lost). Now the commit is one rename of the `current` link.
  const fs::path dir = freshDir("killed");
  ASSERT_EQ(bake(dir, 32).exitCode, 0);
  int oldSeen = 0, newSeen = 0;
  for (int at = 1; at <= 60; at += 2) {
    const std::string inject = "LD_PRELOAD=" + std::string(PRISM_KILL_AT_RENAME) +
                               " PRISM_KILL_AT_RENAME=" + std::to_string(at) +
                               " ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0 ";
    const test::ToolRun run = bake(dir, 16, inject);
    ASSERT_TRUE(fs::exists(dir / "bake.json")) << "killed at rename " << at << ": no complete bake shown";
    const bool isNew = test::readText(dir / "bake.json").find("\"size\": 16") != std::string::npos;
    expectOneBake(dir, isNew ? 16 : 32);
    (isNew ? newSeen : oldSeen)++;
    if (run.exitCode == 0) break;  // past the last rename: nothing was killed
    if (isNew) {                   // the new set went live; start over from a 32 bake
      ASSERT_EQ(bake(dir, 32).exitCode, 0);
    }
  }
  EXPECT_GT(oldSeen, 0) << "no kill landed before the swap";
  ASSERT_EQ(bake(dir, 16).exitCode, 0);  // the next run replaces the set and cleans up
  expectOneBake(dir, 16);
  EXPECT_EQ(sets(dir).size(), 1u) << "dead sets were left";
}

// Finding 9: a rename that failed mid-commit (an immutable old file) exited 1 having
// deleted bake.json and replaced 12 of 16 files. Now any rename that fails leaves the old
// set shown whole.
TEST(BakeFolderTool, ARenameThatFailsAnywhereLeavesTheOldSetWhole) {
  const fs::path dir = freshDir("rename_fails");
  ASSERT_EQ(bake(dir, 32).exitCode, 0);
  int failed = 0;
  for (int at = 1; at <= 60; at += 2) {
    const std::string inject = "LD_PRELOAD=" + std::string(PRISM_KILL_AT_RENAME) +
                               " PRISM_FAIL_AT_RENAME=" + std::to_string(at) +
                               " ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0 ";
    const test::ToolRun run = bake(dir, 16, inject);
    if (run.exitCode == 0) {  // past the last rename
      expectOneBake(dir, 16);
      break;
    }
    ++failed;
    EXPECT_NE(run.output.find(dir.string()), std::string::npos) << "rename " << at << ": " << run.output;
    expectOneBake(dir, 32);
  }
  EXPECT_GT(failed, 3);
  EXPECT_EQ(sets(dir).size(), 1u) << "a failed run's set was left";
}

// Finding 13: a sun.json of an earlier bake with --extract-sun stayed beside a bake
// without it, unlisted.
TEST(BakeFolderTool, ARebakeWithoutTheSunLeavesNoSunJson) {
  const fs::path dir = freshDir("sun");
  const fs::path sky = dir.parent_path() / "sun_sky.exr";
  ImageRgba32f image = ImageRgba32f::filled(256, 128, 1.0f, 1.0f, 1.0f);
  for (uint32_t y = 30; y < 32; ++y)
    for (uint32_t x = 80; x < 82; ++x) image.at(x, y)[0] = image.at(x, y)[1] = image.at(x, y)[2] = 1e6f;
  ASSERT_TRUE(writeExr(sky, image, ExrPixelType::Float).ok());
  test::ToolRun run = test::runTool(PRISM_BAKE_PATH, "--env " + sky.string() + " --extract-sun --size 16" +
                                                         std::string(kFast) + " --out " + dir.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  ASSERT_TRUE(fs::exists(dir / "sun.json"));
  EXPECT_TRUE(manifest(dir).count("sun.json"));
  run = test::runTool(PRISM_BAKE_PATH,
                      "--env " + sky.string() + " --size 16" + std::string(kFast) + " --out " + dir.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_FALSE(fs::exists(dir / "sun.json"));
  expectOneBake(dir, 16);
}

// A bake an older Prism wrote (regular files in DIR) is adopted, then replaced whole.
TEST(BakeFolderTool, AnOlderVersionsBakeIsAdoptedAndReplaced) {
  const fs::path dir = freshDir("legacy");
  const fs::path source = freshDir("legacy_source");
  ASSERT_EQ(bake(source, 32).exitCode, 0);
  for (const std::string& name : entries(source))
    fs::copy_file(source / name, dir / name);  // through the links
  std::ofstream(dir / "showcase.png") << "a render beside the bake";
  ASSERT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "bake.json")));
  const test::ToolRun run = bake(dir, 16);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  expectOneBake(dir, 16, {"showcase.png"});
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "bake.json")));
  EXPECT_EQ(sets(dir).size(), 1u);
}

TEST(BakeFolderTool, SigtermWhileWritingIsNamedAndTheFolderKeepsItsBake) {
  // SIGTERM delivered at the 3rd rename (a staged file's temporary moving into place).
  const fs::path dir = freshDir("sigterm");
  ASSERT_EQ(bake(dir, 16).exitCode, 0);
  const std::string before = test::readText(dir / "bake.json");
  const test::ToolRun run = bake(dir, 32,
                                 "LD_PRELOAD=" + std::string(PRISM_KILL_AT_RENAME) +
                                     " PRISM_KILL_AT_RENAME=3 PRISM_KILL_SIGNAL=15 "
                                     "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0 ");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("interrupted by Terminated while writing the bake into " + dir.string() +
                            ": nothing was moved in"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(test::readText(dir / "bake.json"), before);
  expectOneBake(dir, 16);
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find("prism-tmp"), std::string::npos) << entry.path();
    EXPECT_EQ(entry.path().string().find("staging"), std::string::npos) << entry.path();
  }
}

TEST(BakeFolderTool, AFileSizeLimitIsANamedErrorAndTheFolderKeepsItsBake) {
  // Before: killed by SIGXFSZ (exit 153), .prism-tmp files left behind.
  const fs::path dir = freshDir("file_size_limit");
  ASSERT_EQ(bake(dir, 16).exitCode, 0);
  const std::string before = test::readText(dir / "bake.json");
  const test::ToolRun run = bake(dir, 64, "ulimit -f 100; ");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find(dir.string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("File too large"), std::string::npos) << run.output;
  EXPECT_EQ(test::readText(dir / "bake.json"), before);
  expectOneBake(dir, 16);
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find("prism-tmp"), std::string::npos) << entry.path();
    EXPECT_EQ(entry.path().string().find("staging"), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace prism
