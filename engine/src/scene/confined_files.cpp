#include "scene/confined_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <system_error>

namespace prism::scene {

namespace fs = std::filesystem;

ConfinedFiles::ConfinedFiles(const fs::path& root, const fs::path& base, uint64_t maxBytes)
    : base_(base.string()), maxBytes_(maxBytes) {
  std::error_code error;
  root_ = fs::canonical(root, error);
  if (error) root_ = fs::absolute(root, error).lexically_normal();  // empty on an error: nothing is inside
}

namespace {

// Whether canonical `path` is `root` or below it.
bool isInside(const fs::path& path, const fs::path& root) {
  const auto mismatch = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return mismatch.first == root.end();
}

// The file an open descriptor names (after every symlink), from /proc.
fs::path openedPath(int descriptor) {
  std::error_code error;
  const fs::path link = fs::read_symlink("/proc/self/fd/" + std::to_string(descriptor), error);
  return error ? fs::path() : link;
}

}  // namespace

// Reads the regular file `path` whole, refusing anything else (a FIFO or device would
// block or never end) and files over `maxBytes`; with `confinedTo`, also a file that the
// opened descriptor shows to lie outside it (a symlink swapped in after the check).
bool readRegularFile(const fs::path& path, uint64_t maxBytes, std::vector<unsigned char>& out, std::string& why,
                     const fs::path* confinedTo) {
  // O_NONBLOCK: opening a FIFO for reading would wait for a writer.
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (descriptor < 0) {
    why = "cannot open it: " + std::generic_category().message(errno);
    return false;
  }
  struct stat info {};
  bool ok = ::fstat(descriptor, &info) == 0;
  if (!ok) {
    why = "cannot stat it: " + std::generic_category().message(errno);
  } else if (!S_ISREG(info.st_mode)) {
    why = "it is not a regular file (a FIFO, device or folder)";
    ok = false;
  } else if (uint64_t(info.st_size) > maxBytes) {
    why = "it is " + std::to_string(info.st_size) + " bytes, over the limit of " + std::to_string(maxBytes);
    ok = false;
  } else if (confinedTo != nullptr && !isInside(openedPath(descriptor), *confinedTo)) {
    why = "it leads outside " + confinedTo->string();
    ok = false;
  }
  if (ok) {
    out.resize(size_t(info.st_size));
    size_t done = 0;
    while (done < out.size()) {
      const ssize_t got = ::read(descriptor, out.data() + done, out.size() - done);
      if (got <= 0) {
        why = got == 0 ? "it ended early" : "read failed: " + std::generic_category().message(errno);
        ok = false;
        break;
      }
      done += size_t(got);
    }
  }
  ::close(descriptor);
  return ok;
}

bool ConfinedFiles::read(const std::string& path, std::vector<unsigned char>& out, std::string& why) const {
  // tinygltf joins the glTF's folder and the uri: an absolute uri shows as "folder//...".
  if (path.compare(0, base_.size() + 2, base_ + "//") == 0) {
    why = "absolute paths are refused (uris resolve relative to the glTF's folder)";
    return false;
  }
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(fs::path(path), error);
  if (error || !isInside(resolved, root_)) {
    why = "it leads outside " + root_.string() + " (to " + resolved.string() +
          "); an allowed root (the tools' --asset-root) lets files there be read";
    return false;
  }
  return readRegularFile(resolved, maxBytes_, out, why, &root_);
}

std::string ConfinedFiles::refusal(const std::string& uri) const {
  for (const auto& [path, why] : refusals_) {
    if (path.size() > uri.size() && path.compare(path.size() - uri.size(), uri.size(), uri) == 0 &&
        path[path.size() - uri.size() - 1] == '/')
      return why;
  }
  return {};
}

tinygltf::FsCallbacks ConfinedFiles::callbacks() {
  tinygltf::FsCallbacks callbacks{};
  callbacks.user_data = this;
  // Existence is answered by the read itself, which explains a refusal.
  callbacks.FileExists = [](const std::string&, void*) { return true; };
  callbacks.ExpandFilePath = [](const std::string& path, void*) { return path; };  // no ~ or $VAR expansion
  callbacks.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& path,
                               void* self) {
    const auto* files = static_cast<const ConfinedFiles*>(self);
    std::string why;
    if (files->read(path, *out, why)) return true;
    files->refusals_.emplace_back(path, why);
    if (err) *err += why;
    return false;
  };
  callbacks.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "the glTF loader writes nothing";
    return false;
  };
  return callbacks;
}

}  // namespace prism::scene
