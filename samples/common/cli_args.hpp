// Command-line values for the sample tools, each refused with a message that names the
// flag and what was expected.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>

#include "prism/image/radiance_policy.hpp"
#include "prism/result.hpp"

namespace prism::cli {

// A whole number in [low, high].
Result<uint32_t> wholeNumber(const std::string& flag, const char* text, uint32_t low, uint32_t high);
// A finite number in [low, high].
Result<float> number(const std::string& flag, const char* text, float low, float high);
// Three finite numbers "X,Y,Z".
Result<glm::vec3> vector3(const std::string& flag, const char* text);
// --non-finite error|zero: what an environment image's NaN and infinite texels do.
Result<NonFinitePixels> nonFinitePolicy(const std::string& flag, const char* text);
// Prints each line of `lines` to stderr as `tool`'s warning.
void printWarnings(const char* tool, const std::string& lines);

}  // namespace prism::cli
