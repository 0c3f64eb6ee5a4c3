// prism-bake's output folder holds exactly one bake's files: a smaller bake leaves no
// stale levels, concurrent bakes leave one complete set, a killed run's staging is
// cleaned up, and a file-size limit is a named error that leaves the folder as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "bake_outputs.hpp"
#include "image_diff.hpp"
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

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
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

TEST(BakeFolderTool, StagingOfARunThatIsGoneIsRemoved) {
  const fs::path dir = freshDir("stale_staging");
  fs::create_directories(dir / ".prism-bake-staging-999999999-abcdef");  // no such process
  std::ofstream(dir / ".prism-bake-staging-999999999-abcdef" / "environment.exr") << "half written";
  fs::create_directories(dir / ".prism-bake-staging");  // the fixed name of older versions
  const fs::path live = dir / (".prism-bake-staging-" + std::to_string(::getpid()) + "-ghijkl");
  fs::create_directories(live);  // a run still going (this test)
  ASSERT_EQ(bake(dir, 16).exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / ".prism-bake-staging-999999999-abcdef"));
  EXPECT_FALSE(fs::exists(dir / ".prism-bake-staging"));
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(live);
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

TEST(BakeFolderTool, AKillAtAnyRenameNeverLeavesAMixedSetClaimedComplete) {
  // Before: SIGKILL at the 13th rename left 10 new files, 5 old ones and the new bake.json.
  const fs::path dir = freshDir("killed");
  ASSERT_EQ(bake(dir, 32).exitCode, 0);
  bool killedInCommit = false;
  // The staged writes rename their temporaries first, then the commit renames the set.
  for (int at = 1; at <= 40; at += 3) {
    const std::string inject = "LD_PRELOAD=" + std::string(PRISM_KILL_AT_RENAME) +
                               " PRISM_KILL_AT_RENAME=" + std::to_string(at) +
                               " ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0 ";
    const test::ToolRun run = bake(dir, 16, inject);
    std::set<std::string> left;
    for (const std::string& name : entries(dir)) {
      if (name.rfind(".prism-bake-staging-", 0) != 0) left.insert(name);  // a dead run's, removed next time
    }
    if (fs::exists(dir / "bake.json")) {
      // Whatever bake.json claims is exactly what is there: the old set whole, or the new one.
      EXPECT_EQ(left, manifest(dir)) << "killed at rename " << at;
      if (run.exitCode == 0) break;  // past the last rename: nothing was killed
    } else {
      killedInCommit = true;  // mid-commit: no complete bake is claimed
      EXPECT_NE(run.exitCode, 0) << "killed at rename " << at;
    }
  }
  EXPECT_TRUE(killedInCommit) << "no kill landed inside the commit";
  ASSERT_EQ(bake(dir, 16).exitCode, 0);  // the next run replaces the set and cleans up
  expectOneBake(dir, 16);
  for (const std::string& name : entries(dir)) EXPECT_EQ(name.find("staging"), std::string::npos) << name;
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
