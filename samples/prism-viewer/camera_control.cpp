#include "camera_control.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace {
constexpr float kRadiansPerPixel = 0.005f;
constexpr float kPitchLimit = 1.55f;  // just short of straight up or down
}  // namespace

glm::vec3 CameraControl::forward() const {
  return {-std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), -std::cos(yaw_) * std::cos(pitch_)};
}

void CameraControl::fromEyeAndForward(const glm::vec3& eye, const glm::vec3& direction, float distance) {
  const glm::vec3 f = glm::normalize(direction);
  pitch_ = std::asin(std::clamp(f.y, -1.0f, 1.0f));
  yaw_ = std::atan2(-f.x, -f.z);
  distance_ = std::max(distance, framing_.distance * 0.05f);
  target_ = eye + f * distance_;
}

void CameraControl::open(const prism::scene::Scene& scene, int camera) {
  framing_ = prism::cli::frameScene(scene);
  exact_.reset();
  if (camera < 0 || camera >= int(scene.cameras.size())) {
    frameScene();
    return;
  }
  const prism::scene::Camera& chosen = scene.cameras[size_t(camera)];
  const glm::vec3 eye(chosen.world[3]);
  const glm::vec3 direction = -glm::vec3(chosen.world[2]);
  fromEyeAndForward(eye, direction, glm::dot(framing_.centre - eye, glm::normalize(direction)));
  yfov_ = chosen.yfov, near_ = chosen.znear, far_ = chosen.zfar;
  exact_ = chosen;
}

void CameraControl::frameScene() {
  exact_.reset();
  fromEyeAndForward(framing_.centre + framing_.direction * framing_.distance, -framing_.direction,
                    framing_.distance);
  yfov_ = framing_.yfov, near_ = framing_.distance * 0.01f, far_ = framing_.distance * 10.0f;
  exactFraming_ = true;
}

void CameraControl::orbit(float dx, float dy) {
  moved();
  exactFraming_ = false;
  yaw_ -= dx * kRadiansPerPixel;
  pitch_ = std::clamp(pitch_ + dy * kRadiansPerPixel, -kPitchLimit, kPitchLimit);
}

void CameraControl::look(float dx, float dy) {
  const glm::vec3 eyeBefore = eye();
  orbit(-dx, -dy);
  target_ = eyeBefore + forward() * distance_;  // turn about the eye, not the target
}

void CameraControl::pan(float dx, float dy) {
  moved();
  exactFraming_ = false;
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  const float scale = distance_ * 2.0f * std::tan(0.5f * yfov_) / 720.0f;  // about a pixel's worth at the target
  target_ += (-dx * right + dy * up) * scale;
}

void CameraControl::zoom(float steps) {
  moved();
  exactFraming_ = false;
  distance_ = std::max(distance_ * std::pow(0.9f, steps), framing_.distance * 0.02f);
}

void CameraControl::fly(float forwardAmount, float rightAmount, float upAmount) {
  moved();
  exactFraming_ = false;
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  target_ += (f * forwardAmount + right * rightAmount + glm::vec3(0, 1, 0) * upAmount) * framing_.distance;
}

void CameraControl::place(const glm::vec3& eyePoint, const glm::vec3& targetPoint) {
  moved();
  exactFraming_ = false;
  fromEyeAndForward(eyePoint, targetPoint - eyePoint, glm::length(targetPoint - eyePoint));
}

void CameraControl::followPath(const std::vector<CameraKey>& path, uint64_t frame) {
  const CameraKey* before = &path.front();
  const CameraKey* after = &path.back();
  for (const CameraKey& key : path) {
    if (key.frame <= frame) before = &key;
    if (key.frame >= frame) {
      after = &key;
      break;
    }
  }
  if (after->frame < before->frame) after = before;
  const float t = after->frame == before->frame
                      ? 0.0f
                      : float(frame - before->frame) / float(after->frame - before->frame);
  place(glm::mix(before->eye, after->eye, t), glm::mix(before->target, after->target, t));
}

prism::math::ViewCamera CameraControl::camera(float aspect) const {
  if (exact_) return exact_->viewCamera(aspect);
  if (exactFraming_) return framing_.camera(aspect);
  return prism::math::lookAtCamera(eye(), target_, yfov_, aspect, near_, far_);
}
