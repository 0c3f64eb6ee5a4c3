// prism-viewer: an interactive viewer on Prism's public API (GLFW + Dear ImGui), and the
// proof that a windowed host can be built on it alone: its own instance, device and
// swapchain, Prism on them through Context::createFromHost. See viewer_options.cpp for
// the usage, README.md for the controls.
#include <cstdio>

#include "guarded_main.hpp"
#include "viewer.hpp"

namespace {
int toolMain(int argc, char** argv) {
  const prism::Result<ViewerOptions> options = parseViewerOptions(argc, argv);
  if (!options) {
    std::fprintf(stderr, "prism-viewer: %s\n", options.error().message.c_str());
    return 1;
  }
  return runViewer(*options);
}
}  // namespace

int main(int argc, char** argv) { return prism::cli::guardedMain("prism-viewer", argc, argv, toolMain); }
