#include "bake_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <set>
#include <system_error>

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagingPrefix = ".prism-bake-staging-";

prism::Error folderError(const fs::path& path, const std::string& problem) {
  return prism::Error{path.string() + ": " + problem};
}

// Staging of a run that is gone: .prism-bake-staging-<pid>-XXXXXX whose pid is not alive
// (or the fixed name older versions used).
bool isDeadStaging(const std::string& name) {
  if (name == ".prism-bake-staging") return true;
  if (name.rfind(kStagingPrefix, 0) != 0) return false;
  const long pid = std::strtol(name.c_str() + std::char_traits<char>::length(kStagingPrefix), nullptr, 10);
  return pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

bool BakeFolder::isBakeOutput(const std::string& name) {
  static const std::set<std::string> fixed = {"environment.exr",
                                              "irradiance.exr",
                                              "irradiance.ktx2",
                                              "brdf_lut.exr",
                                              "specular.ktx2",
                                              "sh9.json",
                                              "bake.json",
                                              "preview_environment.png",
                                              "preview_specular.png",
                                              "preview_irradiance.png"};
  if (fixed.count(name)) return true;
  // specular_mip<N>.exr
  const std::string prefix = "specular_mip", suffix = ".exr";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  const std::string level = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return level.find_first_not_of("0123456789") == std::string::npos;
}

BakeFolder::BakeFolder(fs::path out, fs::path staging) : out_(std::move(out)), staging_(std::move(staging)) {}

BakeFolder::BakeFolder(BakeFolder&& other) noexcept
    : out_(std::move(other.out_)), staging_(std::move(other.staging_)) {
  other.staging_.clear();
}

BakeFolder::~BakeFolder() {
  std::error_code ignored;
  if (!staging_.empty()) fs::remove_all(staging_, ignored);
}

prism::Result<BakeFolder> BakeFolder::stage(const fs::path& out) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error || !fs::is_directory(out)) return folderError(out, "cannot create folder: " + error.message());
  for (const auto& entry : fs::directory_iterator(out, error)) {
    if (entry.is_directory() && isDeadStaging(entry.path().filename().string())) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
  std::string name = (out / (kStagingPrefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (::mkdtemp(name.data()) == nullptr)
    return folderError(name, std::string("cannot create the staging folder: ") + std::strerror(errno));
  return BakeFolder(out, name);
}

prism::Status BakeFolder::commit(const std::string& manifest) {
  // One commit at a time: the last complete set wins whole.
  const int lock = ::open(out_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
    if (lock >= 0) ::close(lock);
    return folderError(out_, std::string("cannot lock the folder: ") + std::strerror(errno));
  }
  std::error_code error;
  std::set<std::string> staged;
  for (const auto& entry : fs::directory_iterator(staging_, error))
    staged.insert(entry.path().filename().string());
  prism::Status status;
  fs::remove(out_ / manifest, error);  // from here until the end, no complete bake is claimed
  for (const std::string& name : staged) {
    if (name == manifest) continue;
    fs::rename(staging_ / name, out_ / name, error);
    if (error) {
      status = folderError(out_ / name, "cannot move into place: " + error.message());
      break;
    }
  }
  if (status) {
    for (const auto& entry : fs::directory_iterator(out_, error)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && isBakeOutput(name) && !staged.count(name)) {
        std::error_code ignored;
        fs::remove(entry.path(), ignored);
      }
    }
    fs::rename(staging_ / manifest, out_ / manifest, error);
    if (error) status = folderError(out_ / manifest, "cannot move into place: " + error.message());
  }
  ::close(lock);  // releases the lock
  return status;
}
