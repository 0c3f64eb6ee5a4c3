#include "math/procedural.hpp"

#include <algorithm>
#include <cmath>

namespace prism::math {
namespace {

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float lerp(float a, float b, float t) { return a + (b - a) * t; }

float latticeValue(int32_t x, int32_t y, int32_t z) { return float(latticeHash(x, y, z) >> 8) / 16777215.0f; }

// One of the 12 cube-edge directions, dotted with the offset from the lattice point.
float gradientDot(int32_t x, int32_t y, int32_t z, const glm::vec3& d) {
  const uint32_t h = latticeHash(x, y, z) % 12u;
  const float a = (h & 1u) ? -1.0f : 1.0f, b = (h & 2u) ? -1.0f : 1.0f;
  switch (h >> 2) {
    case 0:
      return a * d.x + b * d.y;
    case 1:
      return a * d.x + b * d.z;
    default:
      return a * d.y + b * d.z;
  }
}

// Trilinear blend of corner(dx, dy, dz) with quintic weights.
template <typename Corner>
float blendCorners(const glm::vec3& p, Corner corner) {
  const glm::vec3 cell(std::floor(p.x), std::floor(p.y), std::floor(p.z));
  const glm::vec3 f = p - cell;
  const auto i = int32_t(cell.x), j = int32_t(cell.y), k = int32_t(cell.z);
  const float u = fade(f.x), v = fade(f.y), w = fade(f.z);
  auto at = [&](int32_t dx, int32_t dy, int32_t dz) {
    return corner(i + dx, j + dy, k + dz, f - glm::vec3(float(dx), float(dy), float(dz)));
  };
  const float x00 = lerp(at(0, 0, 0), at(1, 0, 0), u), x10 = lerp(at(0, 1, 0), at(1, 1, 0), u);
  const float x01 = lerp(at(0, 0, 1), at(1, 0, 1), u), x11 = lerp(at(0, 1, 1), at(1, 1, 1), u);
  return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

}  // namespace

uint32_t latticeHash(int32_t x, int32_t y, int32_t z) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ uint32_t(z) * 0xcb1ab31fu;
  h ^= h >> 16;  // lowbias32's finalizer
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

float valueNoise(const glm::vec3& p) {
  return blendCorners(
      p, [](int32_t x, int32_t y, int32_t z, const glm::vec3&) { return latticeValue(x, y, z); });
}

float gradientNoise(const glm::vec3& p) {
  return blendCorners(
      p, [](int32_t x, int32_t y, int32_t z, const glm::vec3& d) { return gradientDot(x, y, z, d); });
}

float fbm(const glm::vec3& p, uint32_t octaves) {
  float sum = 0.0f, amplitude = 1.0f, total = 0.0f, frequency = 1.0f;
  for (uint32_t i = 0; i < std::max(octaves, 1u); ++i) {
    sum += amplitude * gradientNoise(p * frequency);
    total += amplitude;
    amplitude *= 0.5f;
    frequency *= 2.0f;
  }
  return sum / total;
}

float patternValue(uint32_t pattern, const glm::vec3& p, uint32_t octaves) {
  switch (pattern) {
    case 1: {
      const auto parity = int32_t(std::floor(p.x)) + int32_t(std::floor(p.y)) + int32_t(std::floor(p.z));
      return (parity & 1) == 0 ? 0.0f : 1.0f;
    }
    case 2:
      return valueNoise(p);
    case 3:
      return std::clamp(0.5f + 0.5f * gradientNoise(p), 0.0f, 1.0f);
    case 4:
      return std::clamp(0.5f + 0.5f * fbm(p, octaves), 0.0f, 1.0f);
    case 5:
      return 0.5f + 0.5f * std::sin(6.0f * p.x + 5.0f * fbm(p, octaves));
    case 6: {
      const float rings = 3.0f * std::sqrt(p.x * p.x + p.z * p.z) + 0.8f * fbm(p, octaves);
      return rings - std::floor(rings);
    }
    default:
      return 0.0f;
  }
}

}  // namespace prism::math
