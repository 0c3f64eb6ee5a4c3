#include "image/atomic_write.hpp"

#include <system_error>

namespace prism::image {

Status writeAtomically(const std::filesystem::path& destination,
                       const std::function<Status(const std::filesystem::path& temporary)>& write) {
  std::filesystem::path temporary = destination;
  temporary += ".prism-tmp";
  Status status = write(temporary);
  std::error_code error;
  if (status) {
    std::filesystem::rename(temporary, destination, error);
    if (!error) return {};
    status = Error{destination.string() + ": cannot replace with the written file: " + error.message()};
  }
  std::filesystem::remove(temporary, error);  // best effort; the write already failed
  return status;
}

}  // namespace prism::image
