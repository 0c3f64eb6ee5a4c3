// The file access tinygltf is given (its FsCallbacks): uris resolved relative to the glTF's
// folder, confined to an allowed root, regular files only, with a size limit. Why a read
// was refused is kept for the loader's error, which names the uri.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace prism::scene {

// Reads the regular file `path` whole; else false with `why` set (not a regular file,
// over `maxBytes`, unreadable). With `confinedTo`, the opened file must lie inside it.
bool readRegularFile(const std::filesystem::path& path, uint64_t maxBytes, std::vector<unsigned char>& out,
                     std::string& why, const std::filesystem::path* confinedTo = nullptr);

class ConfinedFiles {
 public:
  // `root` must exist; it is resolved (symlinks and all) once here. `base`: the folder
  // tinygltf joins uris to (the glTF's).
  ConfinedFiles(const std::filesystem::path& root, const std::filesystem::path& base, uint64_t maxBytes);

  // tinygltf's callbacks, reading through this object (it must outlive the load).
  tinygltf::FsCallbacks callbacks();

  // Reads `path` into `out` if it may be read; else false with `why` set.
  bool read(const std::string& path, std::vector<unsigned char>& out, std::string& why) const;

  // Why the read of the file whose path ends in `/uri` was refused ("" if none was).
  std::string refusal(const std::string& uri) const;

 private:
  std::filesystem::path root_;  // canonical
  std::string base_;
  uint64_t maxBytes_;
  mutable std::vector<std::pair<std::string, std::string>> refusals_;  // path, why
};

}  // namespace prism::scene
