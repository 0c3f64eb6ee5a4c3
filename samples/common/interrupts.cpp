#include "interrupts.hpp"

#include <csignal>
#include <cstring>

namespace prism::cli {
namespace {

std::atomic<int> gInterrupt = 0;  // a signal handler can only reach a global

void interrupt(int signal) { gInterrupt = signal; }

}  // namespace

const std::atomic<int>& catchInterrupts() {
  struct sigaction action {};
  action.sa_handler = interrupt;  // no SA_RESTART: a write in progress stops with EINTR
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGHUP, &action, nullptr);  // a closed terminal: the same clean stop
  std::signal(SIGXFSZ, SIG_IGN);
  return gInterrupt;
}

std::string interruption(int signal) { return std::string("interrupted by ") + strsignal(signal); }

}  // namespace prism::cli
