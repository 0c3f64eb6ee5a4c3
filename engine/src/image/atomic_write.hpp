// Write-then-rename, so a failed or interrupted write never leaves a partial file at the
// destination, and no temporary outlives its writer.
#pragma once

#include <filesystem>
#include <functional>

#include "prism/result.hpp"

namespace prism::image {

// Calls `write` with a path to a new, unnamed file in `destination`'s folder (O_TMPFILE,
// written through /proc/self/fd: the path leads to the file Prism created whatever is
// done to names in the folder meanwhile), then gives it a short temporary name and
// renames that over `destination`. On filesystems without O_TMPFILE the file is made
// exclusively under that short name instead. Either way the writer holds a flock on it,
// and temporaries whose writer is gone (killed between naming and renaming, or while
// writing on the fallback) are removed by the next write into the folder. A destination
// name too long for the folder is refused before `write` runs.
Status writeAtomically(const std::filesystem::path& destination,
                       const std::function<Status(const std::filesystem::path& temporary)>& write);

// Why a file cannot be written at `destination` (its folder missing, its name too long);
// empty when it can: tools check their outputs before the work.
std::string outputPathProblem(const std::filesystem::path& destination);

}  // namespace prism::image
