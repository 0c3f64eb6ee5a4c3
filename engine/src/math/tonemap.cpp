#include "prism/math/tonemap.hpp"

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>

namespace prism::math {
namespace {

glm::vec3 aces(const glm::vec3& c) {
  // Column-major, as shaders/common/tonemap.glsl.
  const glm::mat3 toRrt(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f,
                        0.83777f);
  const glm::mat3 fromOdt(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f,
                          -0.00605f, 1.07602f);
  const glm::vec3 v = toRrt * c;
  const glm::vec3 fitted =
      (v * (v + 0.0245786f) - 0.000090537f) / (v * (0.983729f * v + 0.4329510f) + 0.238081f);
  return glm::clamp(fromOdt * fitted, 0.0f, 1.0f);
}

glm::vec3 neutral(glm::vec3 c) {
  constexpr float start = 0.8f - 0.04f, desaturation = 0.15f;
  const float x = std::min({c.r, c.g, c.b});
  const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  c -= offset;
  const float peak = std::max({c.r, c.g, c.b});
  if (peak < start) return c;
  constexpr float d = 1.0f - start;
  const float newPeak = 1.0f - d * d / (peak + d - start);
  c *= newPeak / peak;
  const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
  return glm::mix(c, glm::vec3(newPeak), g);
}

}  // namespace

glm::vec3 tonemap(Tonemap mapping, const glm::vec3& radiance) {
  const glm::vec3 c = glm::max(radiance, glm::vec3(0.0f));
  switch (mapping) {
    case Tonemap::Aces:
      return aces(c);
    case Tonemap::Reinhard:
      return c / (1.0f + c);
    case Tonemap::Neutral:
      return neutral(c);
    case Tonemap::None:
      break;
  }
  return c;
}

std::optional<Tonemap> tonemapFromName(std::string_view name) {
  if (name == "none") return Tonemap::None;
  if (name == "aces") return Tonemap::Aces;
  if (name == "reinhard") return Tonemap::Reinhard;
  if (name == "neutral") return Tonemap::Neutral;
  return std::nullopt;
}

}  // namespace prism::math
