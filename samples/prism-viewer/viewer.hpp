// prism-viewer's loop: events and input, the swapchain's life (resize, minimise,
// out-of-date), frames in flight, the UI, and each frame's graph on Prism's public API.
#pragma once

#include "viewer_options.hpp"

// Runs until the window closes (or --frames); the exit code.
int runViewer(const ViewerOptions& options);
