// What the forward-pass tests share: rendering a scene lit by a CPU cube to linear
// radiance, the view ray through a pixel, and bilinear lookups into a CPU cube.
#pragma once

#include <glm/vec3.hpp>

#include <memory>

#include "gpu_fixture.hpp"
#include "prism/context.hpp"
#include "prism/image.hpp"
#include "prism/math/view_camera.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/scene.hpp"

namespace prism::test {

// A GPU test suite that renders frames; its renderer (every pipeline of a frame) is made
// once per suite.
class ForwardRenderTest : public GpuTest {
 public:
  static void TearDownTestSuite();

 protected:
  const render::OfflineRenderer& renderer();
  // Renders `scene` from `camera` at width x height, lit by a probe prefiltered from
  // `environment` (its cube size), with no tonemap: the image is linear radiance.
  Result<render::Frame> renderLinear(const scene::Scene& scene, const CubeRgba32f& environment,
                                     const math::ViewCamera& camera, uint32_t width, uint32_t height,
                                     const passes::ForwardSettings& settings = {});

 private:
  static std::unique_ptr<render::OfflineRenderer> renderer_;
};

// A directional light shining along `direction` (normalized here).
scene::Light directionalLight(const glm::vec3& direction, float intensity = 1.0f);

// The world-space direction of the ray through the centre of pixel (x, y).
glm::vec3 pixelRay(const math::ViewCamera& camera, uint32_t x, uint32_t y, uint32_t width, uint32_t height);

// Bilinear lookup of mip 0 within the face `direction` selects (clamped at its edges).
glm::vec3 sampleCube(const CubeRgba32f& cube, const glm::vec3& direction);

// Where a world point lands in the image, in pixels.
glm::vec2 projectToPixel(const math::ViewCamera& camera, const glm::vec3& point, uint32_t width,
                         uint32_t height);

}  // namespace prism::test
