// The viewer's camera: opens exactly as prism-render's (the scene's first camera, or the
// framing one), then orbits about a target, pans, zooms and flies. A glTF camera is used
// exactly until the user moves away from it.
#pragma once

#include <optional>

#include "prism/math/view_camera.hpp"
#include "prism/scene/scene.hpp"
#include "scene_choice.hpp"
#include "viewer_options.hpp"

class CameraControl {
 public:
  // Opens on scene camera `camera` (-1: the framing camera), keeping the scene's size for
  // the pan, zoom and fly speeds.
  void open(const prism::scene::Scene& scene, int camera);
  void frameScene();  // the framing camera, exactly

  void orbit(float dxPixels, float dyPixels);
  void pan(float dxPixels, float dyPixels);
  void zoom(float wheelSteps);
  void look(float dxPixels, float dyPixels);
  // Moves the eye along its own axes by `amount` of the scene's size.
  void fly(float forward, float right, float up);
  void place(const glm::vec3& eye, const glm::vec3& target);
  // Where --camera-path puts the camera at `frame`: linear between the keyframes around
  // it, held before the first and after the last.
  void followPath(const std::vector<CameraKey>& path, uint64_t frame);

  prism::math::ViewCamera camera(float aspect) const;
  glm::vec3 eye() const { return target_ - forward() * distance_; }
  glm::vec3 target() const { return target_; }

 private:
  glm::vec3 forward() const;
  void fromEyeAndForward(const glm::vec3& eye, const glm::vec3& forward, float distance);
  void moved() { exact_.reset(); }

  prism::cli::SceneFraming framing_;
  std::optional<prism::scene::Camera> exact_;  // a scene camera, until moved
  bool exactFraming_ = false;                 // the framing camera, until moved
  glm::vec3 target_{0.0f};
  float yaw_ = 0.0f, pitch_ = 0.0f;  // of the forward direction: yaw about +Y from -Z
  float distance_ = 1.0f, yfov_ = 0.7853982f, near_ = 0.01f, far_ = 100.0f;
};
