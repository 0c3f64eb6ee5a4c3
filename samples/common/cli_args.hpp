// Command-line values for the sample tools, each refused with a message that names the
// flag and what was expected.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "prism/image/radiance_policy.hpp"
#include "prism/result.hpp"

namespace prism::cli {

// The flags a tool takes, and those it has seen: each flag at most once, a value flag with
// its value, anything else an unknown argument.
class Flags {
 public:
  Flags(std::set<std::string> switches, std::set<std::string> valueFlags)
      : switches_(std::move(switches)), valueFlags_(std::move(valueFlags)) {}
  // Checks argv[at] before it is read: known, not given before, its value present.
  Status accept(int argc, char** argv, int at);
  bool takesValue(const std::string& flag) const { return valueFlags_.count(flag) > 0; }
  bool given(const std::string& flag) const { return seen_.count(flag) > 0; }
  // An error naming both flags when both were given: `why` says what is wrong.
  Status exclusive(const std::string& a, const std::string& b, const std::string& why) const;
  // An error when `flag` was given without `needed`.
  Status needs(const std::string& flag, const std::string& needed, const std::string& why) const;

 private:
  std::set<std::string> switches_, valueFlags_, seen_;
};

// A whole number in [low, high].
Result<uint32_t> wholeNumber(const std::string& flag, const char* text, uint32_t low, uint32_t high);
// A finite number in [low, high].
Result<float> number(const std::string& flag, const char* text, float low, float high);
// "WxH", each side in [1, maxSide].
Result<std::pair<uint32_t, uint32_t>> extent(const std::string& flag, const char* text, uint32_t maxSide);
// Exactly `count` comma-separated, non-empty items.
Result<std::vector<std::string>> list(const std::string& flag, const char* text, size_t count,
                                      const char* what);
// Three finite numbers "X,Y,Z".
Result<glm::vec3> vector3(const std::string& flag, const char* text);
// --non-finite error|zero: what an environment image's NaN and infinite texels do.
Result<NonFinitePixels> nonFinitePolicy(const std::string& flag, const char* text);
// Prints each line of `lines` to stderr as `tool`'s warning.
void printWarnings(const char* tool, const std::string& lines);

}  // namespace prism::cli
