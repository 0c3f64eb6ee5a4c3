// A fault injector for tests, loaded with LD_PRELOAD: the process's Nth rename(2)
// (PRISM_KILL_AT_RENAME=N) kills it with SIGKILL instead, as a crash or the OOM killer
// would mid-commit. Without the variable every rename goes through.
#include <dlfcn.h>

#include <atomic>
#include <csignal>
#include <cstdlib>

namespace {
std::atomic<int> renames{0};
}

extern "C" int rename(const char* from, const char* to) {
  using Rename = int (*)(const char*, const char*);
  static const auto real = reinterpret_cast<Rename>(dlsym(RTLD_NEXT, "rename"));
  if (const char* at = std::getenv("PRISM_KILL_AT_RENAME"); at != nullptr && ++renames == std::atoi(at))
    std::raise(SIGKILL);
  return real(from, to);
}
