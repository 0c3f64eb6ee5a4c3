// The shaders embedded at build time (see cmake/PrismShaders.cmake).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace prism::shaders {

// SPIR-V words of shaders/<name> (e.g. "fill_pattern.comp"); empty when unknown.
std::span<const uint32_t> find(std::string_view name);

}  // namespace prism::shaders
