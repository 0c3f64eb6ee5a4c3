#include "image/atomic_write.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <random>
#include <string>
#include <system_error>

namespace prism::image {
namespace {

constexpr const char* kTemporaryPrefix = ".prism-tmp-";

std::filesystem::path folderOf(const std::filesystem::path& destination) {
  return destination.parent_path().empty() ? "." : destination.parent_path();
}

Error failure(const std::filesystem::path& destination, const std::string& what) {
  return Error{destination.string() + ": " + what + ": " + std::strerror(errno)};
}

std::filesystem::path descriptorPath(int fd) { return "/proc/self/fd/" + std::to_string(fd); }

std::filesystem::path randomTemporary(const std::filesystem::path& folder) {
  static thread_local std::mt19937_64 random{std::random_device{}()};
  char suffix[17];
  std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
  return folder / (std::string(kTemporaryPrefix) + suffix);
}

// Temporaries in `folder` whose writer is gone: no process holds their flock. (An older
// Prism's ".<name>.prism-tmp-XXXXXX" never held one.)
void removeDeadTemporaries(const std::filesystem::path& folder) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kTemporaryPrefix, 0) != 0 && name.find(".prism-tmp-") == std::string::npos) continue;
    if (!entry.is_regular_file(error)) continue;
    const int fd = ::open(entry.path().c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) ::unlink(entry.path().c_str());
    ::close(fd);
  }
}

// The file `write` writes: unnamed where the filesystem allows, else named exclusively.
struct Temporary {
  int fd = -1;
  std::filesystem::path name;  // empty while unnamed
};

Result<Temporary> createTemporary(const std::filesystem::path& destination) {
  const std::filesystem::path folder = folderOf(destination);
  Temporary temporary;
  temporary.fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
  if (temporary.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    for (int attempt = 0; attempt < 16 && temporary.fd < 0; ++attempt) {
      temporary.name = randomTemporary(folder);
      temporary.fd = ::open(temporary.name.c_str(), O_CREAT | O_EXCL | O_RDWR | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (temporary.fd < 0 && errno != EEXIST) break;
    }
  }
  if (temporary.fd < 0) return failure(destination, "cannot create a temporary file beside it");
  ::flock(temporary.fd, LOCK_EX);  // alive while this writer is
  return temporary;
}

// Gives an unnamed temporary its short name (a kill from here to the rename leaves it,
// unlocked, for the next write to remove).
Status nameTemporary(Temporary& temporary, const std::filesystem::path& destination) {
  if (!temporary.name.empty()) return {};
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::filesystem::path name = randomTemporary(folderOf(destination));
    if (::linkat(AT_FDCWD, descriptorPath(temporary.fd).c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) ==
        0) {
      temporary.name = name;
      return {};
    }
    if (errno != EEXIST) break;
  }
  return failure(destination, "cannot name the written file");
}

}  // namespace

std::string outputPathProblem(const std::filesystem::path& destination) {
  const std::filesystem::path folder = folderOf(destination);
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    return "its folder " + folder.string() + " does not exist";
  const long nameMax = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  const size_t longest = nameMax > 0 ? size_t(nameMax) : size_t(NAME_MAX);
  if (destination.filename().string().size() > longest)
    return "its name is longer than the " + std::to_string(longest) + " bytes the folder allows";
  return {};
}

Status writeAtomically(const std::filesystem::path& destination,
                       const std::function<Status(const std::filesystem::path& temporary)>& write) {
  if (const std::string problem = outputPathProblem(destination); !problem.empty())
    return Error{destination.string() + ": " + problem};
  removeDeadTemporaries(folderOf(destination));
  auto created = createTemporary(destination);
  if (!created) return created.error();
  Temporary temporary = *created;
  Status status = write(descriptorPath(temporary.fd));
  if (status && ::fsync(temporary.fd) != 0) status = failure(destination, "cannot sync the written file");
  if (status) status = nameTemporary(temporary, destination);
  if (status && ::rename(temporary.name.c_str(), destination.c_str()) != 0)
    status = failure(destination, "cannot replace with the written file");
  if (!status && !temporary.name.empty()) ::unlink(temporary.name.c_str());  // best effort; the write failed
  ::close(temporary.fd);
  return status;
}

}  // namespace prism::image
