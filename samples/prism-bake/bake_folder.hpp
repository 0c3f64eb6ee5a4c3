// prism-bake's output folder DIR as one bake's set of files, swapped in one atomic step:
// the old complete set or the new one, after any signal, crash or failed call.
//
//   DIR/.prism-bake/sets/<set>/   each set's files (a run stages into a new set)
//   DIR/.prism-bake/sets/<set>.lock  held (flock) by the run writing <set> while it runs
//   DIR/.prism-bake/current -> sets/<set>   the committed set
//   DIR/<output> -> .prism-bake/current/<output>   what readers open (bake.json, ...)
//
// Committing (under an exclusive lock on DIR, one commit at a time) fsyncs the new set,
// makes DIR's links for its files (a new name's link dangles until the swap: the old set
// has no such file), then replaces `current` with one rename and fsyncs: that rename is
// the commit. Links of outputs the new set lacks then dangle (no such file, as in the
// new set) and are removed; so are sets that are neither current nor locked by a live
// run (a lock, not a PID: a run in another PID namespace sharing DIR is live). A bake of
// an older version (regular files in DIR) is first hard-linked into a set of its own, so
// each name keeps its content while it becomes a link. Files in DIR that are not bake
// outputs are left alone, and DIR itself is never renamed (it may be a mount point).
#pragma once

#include <filesystem>
#include <string>

#include "prism/result.hpp"

class BakeFolder {
 public:
  // Creates DIR if needed and this run's set (locked while the object lives).
  static prism::Result<BakeFolder> stage(const std::filesystem::path& out);
  BakeFolder(BakeFolder&& other) noexcept;
  BakeFolder& operator=(BakeFolder&&) = delete;
  ~BakeFolder();  // an uncommitted set is removed; the lock is released

  const std::filesystem::path& staging() const { return set_; }
  // Swaps the staged set in as described above. On failure DIR shows the old set.
  prism::Status commit();

  // Whether `name` is one of prism-bake's outputs.
  static bool isBakeOutput(const std::string& name);

 private:
  BakeFolder(std::filesystem::path out, std::filesystem::path set, int lock);
  std::filesystem::path out_, set_;
  int lock_ = -1;  // the set's lock file, held with flock
  bool committed_ = false;
};
