#include "image/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace prism::image {

std::string inputFileProblem(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  switch (status.type()) {
    case std::filesystem::file_type::regular:
      return "";
    case std::filesystem::file_type::directory:
      return "is a folder, not a file";
    case std::filesystem::file_type::not_found:
      return "no such file";
    case std::filesystem::file_type::fifo:
      return "is a FIFO, not a regular file";
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character:
      return "is a device, not a regular file";
    case std::filesystem::file_type::socket:
      return "is a socket, not a regular file";
    default:
      return error ? "cannot be read: " + error.message() : "is not a regular file";
  }
}

Result<std::vector<uint8_t>> readInputFile(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& problem) { return Error{path.string() + ": " + problem}; };
  if (const std::string problem = inputFileProblem(path); !problem.empty()) return fail(problem);
  // O_NONBLOCK: a FIFO swapped in after the check must not block the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(std::string("cannot open for reading: ") + std::strerror(errno));
  struct stat info {};
  std::vector<uint8_t> bytes;
  std::string problem;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    problem = "is not a regular file";
  } else {
    // Read to the end, not to st_size: /proc files report 0.
    uint8_t chunk[1 << 16];
    for (;;) {
      const ssize_t got = ::read(fd, chunk, sizeof chunk);
      if (got == 0) break;
      if (got < 0) {
        if (errno == EINTR) continue;
        problem = std::string("read failed: ") + std::strerror(errno);
        break;
      }
      bytes.insert(bytes.end(), chunk, chunk + got);
    }
  }
  ::close(fd);
  if (!problem.empty()) return fail(problem);
  if (bytes.empty()) return fail("empty file");
  return bytes;
}

}  // namespace prism::image
