#include "image/input_file.hpp"

#include <fstream>
#include <iterator>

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
  std::ifstream file(path, std::ios::binary);
  if (!file) return fail("cannot open for reading");
  std::vector<uint8_t> bytes;
  try {
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  } catch (const std::exception& error) {
    return fail(std::string("read failed (") + error.what() + ")");
  }
  if (file.bad()) return fail("read failed");
  if (bytes.empty()) return fail("empty file");
  return bytes;
}

}  // namespace prism::image
