#include "image/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace prism::image {
namespace {

// The process umask, read without changing it (umask(2) would, racing other threads).
mode_t currentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::stoul(line.substr(6), nullptr, 8));
  }
  return 022;
}

// A new, empty file beside `destination` with an unpredictable name, made exclusively
// (O_EXCL: an existing file or a planted symlink is never opened), with the permissions an
// ordinary new file would get.
Result<std::filesystem::path> createTemporary(const std::filesystem::path& destination) {
  const std::filesystem::path folder = destination.parent_path().empty() ? "." : destination.parent_path();
  std::string hidden = ".";  // appended piecewise: GCC 12 -O3 warns (falsely) on "." + string
  hidden += destination.filename().string();
  hidden += ".prism-tmp-XXXXXX";
  const std::string pattern = (folder / hidden).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0)
    return Error{destination.string() +
                 ": cannot create a temporary file beside it: " + std::strerror(errno)};
  fchmod(fd, 0666 & ~currentUmask());
  close(fd);
  return std::filesystem::path(name.data());
}

}  // namespace

Status writeAtomically(const std::filesystem::path& destination,
                       const std::function<Status(const std::filesystem::path& temporary)>& write) {
  auto temporary = createTemporary(destination);
  if (!temporary) return temporary.error();
  Status status = write(*temporary);
  std::error_code error;
  if (status) {
    std::filesystem::rename(*temporary, destination, error);
    if (!error) return {};
    status = Error{destination.string() + ": cannot replace with the written file: " + error.message()};
  }
  std::filesystem::remove(*temporary, error);  // best effort; the write already failed
  return status;
}

}  // namespace prism::image
