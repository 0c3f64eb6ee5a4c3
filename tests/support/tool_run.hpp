// Runs a sample tool as a user would (lavapipe pinned), capturing its exit code and its
// stdout and stderr together.
#pragma once

#include <string>

namespace prism::test {

struct ToolRun {
  int exitCode;
  std::string output;
};

ToolRun runTool(const std::string& executable, const std::string& arguments);

}  // namespace prism::test
