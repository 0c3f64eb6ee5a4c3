// Atomic writes (image/atomic_write.hpp): while the writer runs there is no name in the
// folder to swap a symlink into (finding 11: the temporary was reopened by name and a
// planted symlink redirected the write outside the folder), a failed write leaves
// nothing, and an output name too long for the folder is refused before the writer runs.
#include "image/atomic_write.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "bake_outputs.hpp"
#include "image_diff.hpp"

namespace prism::image {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(test::testOutputDir()) / "atomic_write" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir)) found.insert(entry.path().filename().string());
  return found;
}

TEST(AtomicWrite, TheWriterGetsTheFileItselfAndTheFolderShowsNoNameMeanwhile) {
  const fs::path dir = freshDir("unnamed");
  std::ofstream(dir / "other.txt") << "beside it";
  const Status status = writeAtomically(dir / "out.txt", [&](const fs::path& temporary) -> Status {
    EXPECT_EQ(temporary.string().rfind("/proc/self/fd/", 0), 0u) << temporary;
    EXPECT_EQ(names(dir), std::set<std::string>{"other.txt"}) << "a name a symlink could be swapped into";
    std::ofstream(temporary) << "written";
    return {};
  });
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(test::readText(dir / "out.txt"), "written");
  EXPECT_EQ(names(dir), (std::set<std::string>{"other.txt", "out.txt"}));
}

TEST(AtomicWrite, AFailedWriteLeavesNothingAndTheOldFileAsItWas) {
  const fs::path dir = freshDir("failed");
  std::ofstream(dir / "out.txt") << "old";
  const Status status = writeAtomically(dir / "out.txt", [](const fs::path& temporary) -> Status {
    std::ofstream(temporary) << "half";
    return Error{"out.txt: the writer failed"};
  });
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(test::readText(dir / "out.txt"), "old");
  EXPECT_EQ(names(dir), std::set<std::string>{"out.txt"});
}

TEST(AtomicWrite, ANameTooLongIsRefusedBeforeTheWriterRuns) {
  const fs::path dir = freshDir("long");
  bool ran = false;
  const Status status =
      writeAtomically(dir / (std::string(300, 'n') + ".txt"), [&](const fs::path&) -> Status {
        ran = true;
        return {};
      });
  ASSERT_FALSE(status.ok());
  EXPECT_FALSE(ran);
  EXPECT_NE(status.error().message.find("its name is longer than the 255 bytes"), std::string::npos)
      << status.error().message;
  EXPECT_NE(outputPathProblem(dir / "missing" / "out.txt"), "");
}

}  // namespace
}  // namespace prism::image
