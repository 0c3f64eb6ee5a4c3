// A fault injector for tests, loaded with LD_PRELOAD: at the process's Nth rename(2)
// (PRISM_KILL_AT_RENAME=N) it raises SIGKILL, as a crash or the OOM killer would
// mid-commit, or the signal PRISM_KILL_SIGNAL names (15: SIGTERM, as a user's kill).
// PRISM_FAIL_AT_RENAME=N makes the Nth rename fail with EPERM instead (an immutable
// file, chattr +i). Without the variables every rename goes through.
#include <dlfcn.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>

namespace {
std::atomic<int> renames{0};
}

extern "C" int rename(const char* from, const char* to) {
  using Rename = int (*)(const char*, const char*);
  static const auto real = reinterpret_cast<Rename>(dlsym(RTLD_NEXT, "rename"));
  const int count = ++renames;
  if (const char* at = std::getenv("PRISM_KILL_AT_RENAME"); at != nullptr && count == std::atoi(at)) {
    const char* signal = std::getenv("PRISM_KILL_SIGNAL");
    std::raise(signal != nullptr ? std::atoi(signal) : SIGKILL);
  }
  if (const char* at = std::getenv("PRISM_FAIL_AT_RENAME"); at != nullptr && count == std::atoi(at)) {
    errno = EPERM;
    return -1;
  }
  return real(from, to);
}
