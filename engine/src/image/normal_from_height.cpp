#include "image/normal_from_height.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace prism {

ImageRgba32f normalMapFromHeight(const ImageRgba32f& height, float bumpScale) {
  ImageRgba32f normals = ImageRgba32f::filled(height.width, height.height, 0.5f, 0.5f, 1.0f, 1.0f);
  if (height.width == 0 || height.height == 0) return normals;
  auto h = [&](uint32_t x, uint32_t y) { return height.at(x % height.width, y % height.height)[0]; };
  for (uint32_t y = 0; y < height.height; ++y) {
    for (uint32_t x = 0; x < height.width; ++x) {
      const float dhdu = (h(x + 1, y) - h(x + height.width - 1, y)) * float(height.width) / 2.0f;
      const float dhdv = (h(x, y + 1) - h(x, y + height.height - 1)) * float(height.height) / 2.0f;
      const glm::vec3 n = glm::normalize(glm::vec3(-bumpScale * dhdu, -bumpScale * dhdv, 1.0f));
      float* p = normals.at(x, y);
      for (int c = 0; c < 3; ++c) p[c] = 0.5f * n[c] + 0.5f;
    }
  }
  return normals;
}

}  // namespace prism
