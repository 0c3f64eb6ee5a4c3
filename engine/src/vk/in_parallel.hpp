// Two jobs at once where a thread can start, one after the other where none can (a process
// limit or `ulimit -v` makes std::thread throw std::system_error, which once aborted the
// tools): pipeline creation on a CPU device, split over two cores.
#pragma once

#include <functional>
#include <system_error>
#include <thread>

namespace prism::vk {

inline void inParallel(const std::function<void()>& beside, const std::function<void()>& here) {
  std::thread thread;
  try {
    thread = std::thread(beside);
  } catch (const std::system_error&) {
    beside();  // no second thread: the same work, in turn
  }
  here();
  if (thread.joinable()) thread.join();
}

}  // namespace prism::vk
