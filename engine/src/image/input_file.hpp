#pragma once
// The first check of every file Prism reads: it exists and is a regular file (opening a
// FIFO would wait for a writer, a folder or device is never an image).
#include <filesystem>
#include <string>

namespace prism::image {

// Why `path` cannot be read as an input file, or "" when it is a regular file (or a link
// to one): "no such file", "is a folder, not a file", or "is not a regular file (...)".
std::string inputFileProblem(const std::filesystem::path& path);

}  // namespace prism::image
