#pragma once
// The first check of every file Prism reads: it exists and is a regular file (opening a
// FIFO would wait for a writer, a folder or device is never an image).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "prism/result.hpp"

namespace prism::image {

// Why `path` cannot be read as an input file, or "" when it is a regular file (or a link
// to one): "no such file", "is a folder, not a file", or "is not a regular file (...)".
std::string inputFileProblem(const std::filesystem::path& path);

// The whole of `path` (checked as above first, opened without blocking); an error naming
// it when it cannot be read (EIO: /proc/self/mem, where libstdc++'s filebuf threw) or is
// empty. prism::readInputFile is its public face.
Result<std::vector<uint8_t>> readInputFile(const std::filesystem::path& path);

}  // namespace prism::image
