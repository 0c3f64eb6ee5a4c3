#include "image/input_file.hpp"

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

}  // namespace prism::image
