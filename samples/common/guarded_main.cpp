#include "guarded_main.hpp"

#include <cstdio>
#include <exception>
#include <new>
#include <system_error>

namespace prism::cli {

int guardedMain(const char* tool, int argc, char** argv, int (*body)(int, char**)) {
  try {
    return body(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory (an allocation failed; is the address space limited?)\n", tool);
  } catch (const std::system_error& error) {
    std::fprintf(stderr, "%s: system error: %s\n", tool, error.what());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", tool, error.what());
  } catch (...) {
    std::fprintf(stderr, "%s: an unknown exception\n", tool);
  }
  return 1;
}

}  // namespace prism::cli
