// A tool's main with nothing escaping it: an exception thrown anywhere below (an I/O error
// from a library reading /proc/self/mem, std::bad_alloc under `ulimit -v`, a thread that
// cannot start) becomes a named error and exit 1, never an abort.
#pragma once

namespace prism::cli {

// Runs `body(argc, argv)` and returns its exit code, or 1 after printing
// "<tool>: <what was thrown>" to stderr.
int guardedMain(const char* tool, int argc, char** argv, int (*body)(int, char**));

}  // namespace prism::cli
