// The built-in scene of the main job: a 6 m room whose six walls carry the classic
// cube-map example's colours (+X red, -X green, +Y blue, -Y cyan... see the .cpp),
// emissive light panels, a procedural checker floor and a few objects; the probe sits
// at the room's centre.
#pragma once

#include "prism/scene/scene.hpp"

namespace prism::scene {

Scene defaultScene();

}  // namespace prism::scene
