#include "cli_args.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace prism::cli {

Status Flags::accept(int argc, char** argv, int at) {
  const std::string flag = argv[at];
  if (!switches_.count(flag) && !valueFlags_.count(flag))
    return Error{"unknown argument '" + flag + "' (see --help)"};
  if (!seen_.insert(flag).second) return Error{flag + " is given twice"};
  if (valueFlags_.count(flag) && at + 1 >= argc) return Error{flag + " needs a value (see --help)"};
  return {};
}

Status Flags::exclusive(const std::string& a, const std::string& b, const std::string& why) const {
  if (given(a) && given(b)) return Error{a + " and " + b + " " + why};
  return {};
}

Status Flags::needs(const std::string& flag, const std::string& needed, const std::string& why) const {
  if (given(flag) && !given(needed)) return Error{flag + " goes with " + needed + ": " + why};
  return {};
}

Result<std::pair<uint32_t, uint32_t>> extent(const std::string& flag, const char* text, uint32_t maxSide) {
  const std::string value = text;
  const size_t x = value.find('x');
  const auto side = [&](const std::string& digits) -> uint64_t {
    // Digits only, and no more than fit: strtoul would wrap 4294967297 to 1.
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      return 0;
    return std::stoull(digits);
  };
  const uint64_t w = x == std::string::npos ? 0 : side(value.substr(0, x));
  const uint64_t h = x == std::string::npos ? 0 : side(value.substr(x + 1));
  if (w < 1 || h < 1 || w > maxSide || h > maxSide)
    return Error{flag + " " + value + ": expected WxH, 1 to " + std::to_string(maxSide) + " a side"};
  return std::pair{uint32_t(w), uint32_t(h)};
}

Result<std::vector<std::string>> list(const std::string& flag, const char* text, size_t count,
                                      const char* what) {
  std::vector<std::string> items(1);
  for (const char* c = text; *c; ++c) {
    if (*c == ',') {
      items.emplace_back();
    } else {
      items.back() += *c;
    }
  }
  const std::string expected = "expected " + std::to_string(count) + " comma-separated " + what;
  if (items.size() != count)
    return Error{flag + ": " + expected + ", got " + std::to_string(items.size()) + " items"};
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].empty())
      return Error{flag + ": " + expected + ", item " + std::to_string(i + 1) + " is empty"};
  }
  return items;
}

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
