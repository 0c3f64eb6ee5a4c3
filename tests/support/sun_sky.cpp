#include "sun_sky.hpp"

#include <glm/geometric.hpp>

#include <cmath>

#include "math/environment_mapping.hpp"
#include "math/luminance.hpp"

namespace prism::test {

float DiscSun::illuminance() const {
  return float(math::luminance(glm::dvec3(radiance)) * 2.0 * 3.14159265358979 *
               (1.0 - std::cos(angularRadius)));
}

DiscSun daylightSun() {
  return {glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f)), 0.0262f, glm::vec3(2400.0f, 2200.0f, 1800.0f)};
}

glm::vec3 smoothSky(const glm::vec3& d) {
  const float up = 0.5f + 0.5f * d.y;
  return glm::vec3(0.25f, 0.4f, 0.8f) * (0.2f + up) + glm::vec3(0.05f) * (1.0f - up);
}

ImageRgba32f sunSky(uint32_t width, const DiscSun& sun, bool withSun) {
  const uint32_t height = width / 2;
  ImageRgba32f image = ImageRgba32f::filled(width, height, 0, 0, 0, 1);
  const float cosRadius = std::cos(sun.angularRadius);
  const float nearSun = std::cos(sun.angularRadius + 4.0f * 3.14159265f / height);
  constexpr int kSub = 8;  // subsamples a side for texels near the disc's edge
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const glm::vec3 d = math::directionFromEquirect({(x + 0.5f) / width, (y + 0.5f) / height});
      glm::vec3 radiance = smoothSky(d);
      if (withSun && glm::dot(d, sun.direction) > nearSun) {
        int inside = 0;
        for (int sy = 0; sy < kSub; ++sy) {
          for (int sx = 0; sx < kSub; ++sx) {
            const glm::vec3 s = math::directionFromEquirect(
                {(x + (sx + 0.5f) / kSub) / width, (y + (sy + 0.5f) / kSub) / height});
            inside += glm::dot(s, sun.direction) >= cosRadius ? 1 : 0;
          }
        }
        radiance += sun.radiance * (float(inside) / (kSub * kSub));
      }
      float* texel = image.at(x, y);
      texel[0] = radiance.r;
      texel[1] = radiance.g;
      texel[2] = radiance.b;
    }
  }
  return image;
}

}  // namespace prism::test
