// A perspective camera for the forward passes, in Vulkan's clip conventions: clip y points
// down the image, depth runs 0 (near) to 1 (far). World is right-handed, +Y up; the camera
// looks down its local -Z, as glTF cameras do.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace prism::math {

struct ViewCamera {
  glm::vec3 eye{0.0f};
  glm::mat4 view{1.0f};        // world -> camera
  glm::mat4 projection{1.0f};  // camera -> clip
  glm::mat4 viewProjection() const { return projection * view; }
};

// `yfov` in radians, `aspect` = width / height.
ViewCamera lookAtCamera(const glm::vec3& eye, const glm::vec3& target, float yfov, float aspect, float near,
                        float far, const glm::vec3& up = {0.0f, 1.0f, 0.0f});

// A camera placed by its world matrix (camera -> world, looking down local -Z).
ViewCamera cameraFromWorld(const glm::mat4& world, float yfov, float aspect, float near, float far);

}  // namespace prism::math
