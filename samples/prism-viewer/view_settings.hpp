// What the viewer's environment and debug panels (and their command-line flags) set.
#pragma once

#include <cstdint>

#include "prism/passes/forward.hpp"
#include "prism/passes/tonemap.hpp"

// The picture: the scene, or a cross of the global probe's specular chain or irradiance cube.
enum class ViewMode { Shaded, SpecularCross, IrradianceCross };

// What the environment and debug panels edit.
struct ViewSettings {
  prism::passes::TonemapSettings tonemap;
  float skyboxLevel = 0.0f;
  prism::passes::DiffuseSource diffuse = prism::passes::DiffuseSource::Sh9;
  bool multiScatter = true;
  prism::passes::ForwardDebugView debugView = prism::passes::ForwardDebugView::None;
  ViewMode mode = ViewMode::Shaded;
  uint32_t crossLevel = 0;  // which level of the specular chain the cross shows
  bool localProbes = true;
};

// Lines the Debug panel draws over the picture with the UI (not depth tested).
struct Overlays {
  bool influenceBoxes = false;
  bool tangentFrames = false;
};
