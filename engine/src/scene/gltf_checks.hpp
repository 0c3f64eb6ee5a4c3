// The numbers a glTF's scene must hold to be drawn at all, checked while it loads: each
// of these once rendered one flat colour or black with exit 0 (a camera scaled to 0, a
// node scaled 1e30, vertices at 3e38, a light direction of NaN, a base colour of 1e38).
#pragma once

#include <glm/mat4x4.hpp>

#include <string>

#include "prism/scene/scene.hpp"

namespace prism::scene {

// World coordinates past this lose every bit of a float's precision to their size (and
// their squares overflow): a scene larger than 1e15 units is not a scene.
inline constexpr float kMaxWorldCoordinate = 1.0e15f;
// The brightest emission and light intensity Prism shades (nits; candela or lux): the
// sun's disc is about 1.6e9 nits.
inline constexpr float kMaxEmission = 1.0e10f;

// Why `world` cannot place a camera or a light (not finite, or singular: scale 0); empty
// when it can.
std::string orientingTransformProblem(const glm::mat4& world);

// Why `material`'s core factors are out of glTF's ranges (base colour, metallic,
// roughness and emissive factor in [0, 1], emissive strength finite up to kMaxEmission).
std::string materialFactorsProblem(const Material& material, float emissiveStrength);

// Why the loaded scene cannot be drawn: its world bounds not finite or past
// kMaxWorldCoordinate, or a camera whose near plane lies beyond all of it.
std::string sceneExtentProblem(const Scene& scene);

}  // namespace prism::scene
