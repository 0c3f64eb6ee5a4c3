#include "tool_run.hpp"

#include <sys/wait.h>

#include <cstdio>

#include "gpu_fixture.hpp"

namespace prism::test {

ToolRun runTool(const std::string& executable, const std::string& arguments) {
  pinLavapipeEnvironment();
  const std::string command = executable + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ToolRun run{-1, ""};
  if (pipe == nullptr) return run;
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace prism::test
