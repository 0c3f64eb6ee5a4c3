// The showcase: three rows of five spheres in front of a camera named "showcase", for the
// forward pass to show what the probe lighting does. Top: gold metal at roughness 0, 0.25,
// 0.5, 0.75, 1; middle: red dielectric at the same roughness; bottom: a mirror, glass
// (IOR 1.5), water (1.33), diamond (2.42) and a dispersive glass, all solid transmissive
// spheres except the mirror. No room, no lights: it is lit by whatever probe it is given.
#pragma once

#include "prism/scene/scene.hpp"

namespace prism::scene {

Scene showcaseScene();

// The textbook local model (ShadingModel::Classic) in five spheres under one point light,
// left to right: Phong only (ambient + diffuse + specular), a mirror (reflection only),
// refraction only (IOR 1.5, one interface), refraction mixed half with white, and Phong
// plus 30% reflection and 70% refraction. Same camera name and framing as the showcase.
Scene classicScene();

// Surface detail from one height map (raised tiles), left to right: bump mapping, the
// normal map derived from it (normalMapFromHeight), tessellated displacement, vertex
// displacement of a dense sphere, parallax occlusion and relief mapping, in red plastic
// under a point light.
Scene surfaceDetailScene();

}  // namespace prism::scene
