#include "cli_args.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace prism::cli {

Result<uint32_t> wholeNumber(const std::string& flag, const char* text, uint32_t low, uint32_t high) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < long(low) || value > long(high)) {
    return Error{flag + " " + text + ": expected a whole number from " + std::to_string(low) + " to " +
                 std::to_string(high)};
  }
  return uint32_t(value);
}

Result<float> number(const std::string& flag, const char* text, float low, float high) {
  char* end = nullptr;
  const float value = std::strtof(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value < low || value > high) {
    return Error{flag + " " + text + ": expected a number from " + std::to_string(low) + " to " +
                 std::to_string(high)};
  }
  return value;
}

Result<glm::vec3> vector3(const std::string& flag, const char* text) {
  glm::vec3 v;
  char extra;
  if (std::sscanf(text, "%f,%f,%f%c", &v.x, &v.y, &v.z, &extra) != 3 || !std::isfinite(v.x) ||
      !std::isfinite(v.y) || !std::isfinite(v.z)) {
    return Error{flag + " " + text + ": expected three finite numbers X,Y,Z"};
  }
  return v;
}

Result<NonFinitePixels> nonFinitePolicy(const std::string& flag, const char* text) {
  const std::string value = text;
  if (value == "error") return NonFinitePixels::Error;
  if (value == "zero") return NonFinitePixels::Zero;
  return Error{flag + " " + value + ": expected error or zero"};
}

void printWarnings(const char* tool, const std::string& lines) {
  std::istringstream in(lines);
  for (std::string line; std::getline(in, line);) std::fprintf(stderr, "%s: warning: %s\n", tool, line.c_str());
}

}  // namespace prism::cli
