// Signals the sample tools turn into errors: SIGINT, SIGTERM and SIGHUP set a flag the tool checks
// (it then removes what it was writing and says so), and SIGXFSZ is ignored, so a write
// past a file-size limit fails with EFBIG and is reported with its file instead of
// killing the tool with nothing explained and temporaries left.
#pragma once

#include <atomic>
#include <string>

namespace prism::cli {

// Installs the handlers (once); returns the flag: 0, or the signal that arrived.
const std::atomic<int>& catchInterrupts();

// "interrupted by Terminated", for messages.
std::string interruption(int signal);

}  // namespace prism::cli
