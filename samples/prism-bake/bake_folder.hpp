// prism-bake's output folder as one bake's set of files. Each run stages its files in a
// folder of its own inside DIR (.prism-bake-staging-<pid>-XXXXXX), so concurrent runs
// never mix. Committing holds an exclusive lock on DIR: bake.json, the manifest readers
// trust, is removed first, the staged files move in, bake outputs the new set does not
// have (specular_mip7.exr after a smaller bake) are removed, and bake.json comes last. A
// run killed mid-commit leaves no bake.json (no complete bake claimed) and the next run
// replaces the set; staging folders of runs that are gone are removed. Files in DIR that
// are not bake outputs (a render beside it) are left alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "prism/result.hpp"

class BakeFolder {
 public:
  // Creates DIR if needed, removes dead runs' staging, makes this run's.
  static prism::Result<BakeFolder> stage(const std::filesystem::path& out);
  BakeFolder(BakeFolder&& other) noexcept;
  BakeFolder& operator=(BakeFolder&&) = delete;
  ~BakeFolder();  // removes the staging folder (after commit it is empty)

  const std::filesystem::path& staging() const { return staging_; }
  // Moves every staged file into DIR as described above; `manifest` (in the staging
  // folder) goes last.
  prism::Status commit(const std::string& manifest);

  // Whether `name` is one of prism-bake's outputs.
  static bool isBakeOutput(const std::string& name);

 private:
  BakeFolder(std::filesystem::path out, std::filesystem::path staging);
  std::filesystem::path out_, staging_;
};
