// Write-then-rename, so a failed or interrupted write never leaves a partial file
// at the destination.
#pragma once

#include <filesystem>
#include <functional>

#include "prism/result.hpp"

namespace prism::image {

// Calls `write` with a temporary path beside `destination` (a file made exclusively, with
// an unpredictable name: a symlink planted there is never followed), then renames it over
// `destination`. On any failure the temporary is removed and the error returned.
Status writeAtomically(const std::filesystem::path& destination,
                       const std::function<Status(const std::filesystem::path& temporary)>& write);

}  // namespace prism::image
