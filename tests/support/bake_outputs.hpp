// Reading back what prism-bake wrote, for the tests that run it as a user does: sh9.json
// parsed strictly, every output checked finite, and integrals of radiance over the
// sphere for energy checks.
#pragma once

#include <filesystem>
#include <string>

#include "prism/image.hpp"
#include "prism/math/sh9.hpp"

namespace prism::test {

std::string readText(const std::filesystem::path& path);

// sh9.json's 27 numbers, parsed; a missing or non-finite one fails the test.
math::Sh9 readSh9(const std::filesystem::path& path);

// Every float of every output in `out` is finite (and, when `nonNegative`, >= 0), and the
// JSON files hold no nan or inf.
void expectFiniteOutputs(const std::filesystem::path& out, bool nonNegative);

// The integral of the green channel over the sphere, each pixel or texel weighted by its
// exact solid angle.
double equirectIntegral(const ImageRgba32f& image);
double cubeIntegral(const CubeRgba32f& cube);

// The irradiance SH9's L00 turned back into the integral it stands for (L00 = integral
// of L Y00, Y00 = 1 / (2 sqrt(pi))).
double integralFromSh9(const math::Sh9& sh);

}  // namespace prism::test
