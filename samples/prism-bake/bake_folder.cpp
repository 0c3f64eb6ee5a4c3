#include "bake_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>
#include <system_error>
#include <vector>

#include "prism/try.hpp"

namespace fs = std::filesystem;

namespace {

constexpr const char* kHome = ".prism-bake";
constexpr const char* kCurrent = ".prism-bake/current";
constexpr const char* kLegacyStaging = ".prism-bake-staging";  // older versions' staging, by pid

prism::Error folderError(const fs::path& path, const std::string& problem) {
  return prism::Error{path.string() + ": " + problem};
}

std::string lastError() { return std::strerror(errno); }

// fsync(2) of a file or a folder (a folder's entries: the renames and links in it).
bool syncPath(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  return synced;
}

// Whether some process holds the flock on `lock` (a missing file: nobody does).
bool lockHeld(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases it if we took it
  return held;
}

// A symlink at `link` to `target`, replacing whatever is there in one rename (a planted
// symlink is replaced, never followed).
prism::Status placeLink(const fs::path& link, const std::string& target) {
  std::random_device random;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path temporary = link.parent_path() / (".prism-link-" + std::to_string(random()));
    if (::symlink(target.c_str(), temporary.c_str()) != 0) {
      if (errno == EEXIST) continue;
      return folderError(link, "cannot make a link: " + lastError());
    }
    if (::rename(temporary.c_str(), link.c_str()) != 0) {
      const std::string why = lastError();
      ::unlink(temporary.c_str());
      return folderError(link, "cannot move a link into place: " + why);
    }
    return {};
  }
  return folderError(link, "cannot find a free temporary name for a link");
}

bool isLinkTo(const fs::path& path, const std::string& target) {
  std::error_code error;
  return fs::is_symlink(fs::symlink_status(path, error)) && fs::read_symlink(path, error).string() == target;
}

std::string outputLink(const std::string& name) { return std::string(kCurrent) + "/" + name; }

// The set `current` names ("" when there is none).
std::string currentSet(const fs::path& out) {
  std::error_code error;
  const fs::path target = fs::read_symlink(out / kCurrent, error);
  return error ? std::string() : target.filename().string();
}

// Staging of an older version's run that is gone (its pid not alive), or its fixed name.
bool isDeadLegacyStaging(const std::string& name) {
  if (name == kLegacyStaging) return true;
  const std::string prefix = std::string(kLegacyStaging) + "-";
  if (name.rfind(prefix, 0) != 0) return false;
  const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
  return pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
}

// Removes every set that is not current and not locked by a live run, its lock file,
// stale lock files, and dead staging of older versions. Called under DIR's lock.
void removeDeadSets(const fs::path& out) {
  std::error_code error;
  const std::string current = currentSet(out);
  for (const auto& entry : fs::directory_iterator(out / kHome / "sets", error)) {
    const std::string name = entry.path().filename().string();
    const bool lockFile = entry.path().extension() == ".lock";
    const fs::path set = lockFile ? entry.path().parent_path() / entry.path().stem() : entry.path();
    if (set.filename() == current || lockHeld(fs::path(set).concat(".lock"))) continue;
    std::error_code ignored;
    // A lock without its set: a run between making its lock and its set (moments), or one
    // killed there. Only an old one is dead.
    const auto age = fs::file_time_type::clock::now() - fs::last_write_time(entry.path(), ignored);
    if (lockFile && !fs::exists(set, ignored) && age > std::chrono::minutes(1))
      fs::remove(entry.path(), ignored);
    if (!lockFile) {
      fs::remove_all(set, ignored);
      fs::remove(fs::path(set).concat(".lock"), ignored);
    }
  }
  for (const auto& entry : fs::directory_iterator(out, error)) {
    if (entry.is_directory() && isDeadLegacyStaging(entry.path().filename().string())) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

// A bake of an older version (regular files in DIR): hard-linked into a set of its own,
// made current, then each name replaced by a link to the same content.
prism::Status adoptLegacyBake(const fs::path& out) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(out / "bake.json", error))) return {};
  std::string name = (out / kHome / "sets" / "set-legacy-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) return folderError(name, "cannot create a set: " + lastError());
  const fs::path set = name;
  std::vector<std::string> adopted;
  for (const auto& entry : fs::directory_iterator(out, error)) {
    const std::string file = entry.path().filename().string();
    if (!BakeFolder::isBakeOutput(file) || !fs::is_regular_file(entry.symlink_status())) continue;
    if (::link(entry.path().c_str(), (set / file).c_str()) != 0)
      return folderError(entry.path(), "cannot adopt the earlier bake's file: " + lastError());
    adopted.push_back(file);
  }
  syncPath(set);
  PRISM_TRY(placeLink(out / kCurrent, "sets/" + set.filename().string()));
  for (const std::string& file : adopted) PRISM_TRY(placeLink(out / file, outputLink(file)));
  return {};
}

// Links in DIR to outputs the current set lacks: no such file either way, so removed.
void removeDanglingLinks(const fs::path& out) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(out, error)) {
    const std::string name = entry.path().filename().string();
    std::error_code ignored;
    if (BakeFolder::isBakeOutput(name) && isLinkTo(entry.path(), outputLink(name)) &&
        !fs::exists(entry.path(), ignored))
      fs::remove(entry.path(), ignored);
  }
}

}  // namespace

bool BakeFolder::isBakeOutput(const std::string& name) {
  static const std::set<std::string> fixed = {"environment.exr",
                                              "irradiance.exr",
                                              "irradiance.ktx2",
                                              "brdf_lut.exr",
                                              "specular.ktx2",
                                              "sh9.json",
                                              "sun.json",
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

BakeFolder::BakeFolder(fs::path out, fs::path set, int lock)
    : out_(std::move(out)), set_(std::move(set)), lock_(lock) {}

BakeFolder::BakeFolder(BakeFolder&& other) noexcept
    : out_(std::move(other.out_)),
      set_(std::move(other.set_)),
      lock_(other.lock_),
      committed_(other.committed_) {
  other.set_.clear();
  other.lock_ = -1;
}

BakeFolder::~BakeFolder() {
  std::error_code ignored;
  if (!set_.empty() && !committed_) fs::remove_all(set_, ignored);
  if (lock_ >= 0) {
    fs::remove(fs::path(set_).concat(".lock"), ignored);
    ::close(lock_);  // releases the flock
  }
}

prism::Result<BakeFolder> BakeFolder::stage(const fs::path& out) {
  std::error_code error;
  fs::create_directories(out / kHome / "sets", error);
  if (error) return folderError(out, "cannot create the bake's folders: " + error.message());
  // The lock first, held before its set exists: a cleaner never sees an unlocked new set.
  std::string lockName = (out / kHome / "sets" / "set-XXXXXX.lock").string();
  const int lock = ::mkstemps(lockName.data(), 5);
  if (lock < 0) return folderError(lockName, "cannot create the set's lock: " + lastError());
  ::fcntl(lock, F_SETFD, FD_CLOEXEC);
  if (::flock(lock, LOCK_EX) != 0) {
    ::close(lock);
    return folderError(lockName, "cannot lock the set: " + lastError());
  }
  const fs::path set = fs::path(lockName).replace_extension();
  if (!fs::create_directory(set, error)) {
    fs::remove(lockName, error);
    ::close(lock);
    return folderError(set, "cannot create the set: " + error.message());
  }
  return BakeFolder(out, set, lock);
}

prism::Status BakeFolder::commit() {
  // One commit at a time: the last complete set wins whole.
  const int lock = ::open(out_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
    if (lock >= 0) ::close(lock);
    return folderError(out_, "cannot lock the folder: " + lastError());
  }
  const auto commitLocked = [&]() -> prism::Status {
    removeDeadSets(out_);
    PRISM_TRY(adoptLegacyBake(out_));
    // Power loss: the new set's data and names are on disk before it is named current.
    std::error_code error;
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(set_, error)) {
      files.push_back(entry.path().filename().string());
      if (!syncPath(entry.path())) return folderError(out_ / files.back(), "cannot sync: " + lastError());
    }
    if (!syncPath(set_)) return folderError(out_, "cannot sync the new set: " + lastError());
    for (const std::string& name : files) {
      if (isLinkTo(out_ / name, outputLink(name))) continue;
      if (prism::Status placed = placeLink(out_ / name, outputLink(name)); !placed) {
        removeDanglingLinks(out_);  // the new names' links: DIR shows the old set as it was
        return placed;
      }
    }
    // The commit: one rename.
    if (prism::Status swapped = placeLink(out_ / kCurrent, "sets/" + set_.filename().string()); !swapped) {
      removeDanglingLinks(out_);
      return swapped;
    }
    committed_ = true;
    syncPath(out_ / kHome);
    removeDanglingLinks(out_);
    removeDeadSets(out_);  // the previous set
    syncPath(out_);
    return {};
  };
  const prism::Status status = commitLocked();
  ::close(lock);  // releases the lock
  return status;
}
