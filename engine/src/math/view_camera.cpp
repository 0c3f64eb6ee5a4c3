#include "prism/math/view_camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace prism::math {
namespace {

glm::mat4 vulkanPerspective(float yfov, float aspect, float near, float far) {
  glm::mat4 projection = glm::perspectiveRH_ZO(yfov, aspect, near, std::isinf(far) ? 2.0f * near : far);
  if (std::isinf(far)) {  // the limit as far goes to infinity: depth 1 - near / distance
    projection[2][2] = -1.0f;
    projection[3][2] = -near;
  }
  projection[1][1] = -projection[1][1];  // Vulkan's clip y runs down the image
  return projection;
}

}  // namespace

ViewCamera lookAtCamera(const glm::vec3& eye, const glm::vec3& target, float yfov, float aspect, float near,
                        float far, const glm::vec3& up) {
  glm::vec3 upHint = up;
  const glm::vec3 forward = glm::normalize(target - eye);
  if (std::abs(glm::dot(forward, glm::normalize(up))) > 0.999f)
    upHint = {0.0f, 0.0f, -1.0f};  // looking along up
  return {eye, glm::lookAtRH(eye, target, upHint), vulkanPerspective(yfov, aspect, near, far)};
}

ViewCamera cameraFromWorld(const glm::mat4& world, float yfov, float aspect, float near, float far) {
  return {glm::vec3(world[3]), glm::inverse(world), vulkanPerspective(yfov, aspect, near, far)};
}

}  // namespace prism::math
