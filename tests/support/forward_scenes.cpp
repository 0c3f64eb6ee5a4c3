#include "forward_scenes.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>

#include "math/cube_map.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/try.hpp"

namespace prism::test {

std::unique_ptr<render::OfflineRenderer> ForwardRenderTest::renderer_;

void ForwardRenderTest::TearDownTestSuite() {
  renderer_.reset();
  GpuTest::TearDownTestSuite();
}

const render::OfflineRenderer& ForwardRenderTest::renderer() {
  if (!renderer_) {
    auto created = render::OfflineRenderer::create(context());
    if (!created.ok()) ADD_FAILURE() << created.error().message;
    renderer_ = std::make_unique<render::OfflineRenderer>(std::move(*created));
  }
  return *renderer_;
}

Result<render::Frame> ForwardRenderTest::renderLinear(const scene::Scene& scene,
                                                      const CubeRgba32f& environment,
                                                      const math::ViewCamera& camera, uint32_t width,
                                                      uint32_t height,
                                                      const passes::ForwardSettings& settings) {
  const render::OfflineRenderer& frameRenderer = renderer();
  PRISM_TRY_ASSIGN(const scene::GpuScene gpu, scene::GpuScene::upload(context(), scene));
  render::EnvironmentSource source;
  source.cube = &environment;
  render::FrameSettings frame;
  frame.width = width;
  frame.height = height;
  frame.forward = settings;
  frame.forward.camera = camera;
  frame.tonemap.mapping = math::Tonemap::None;
  frame.linearOutput = true;
  return frameRenderer.render(context(), gpu, source, frame);
}

scene::Light directionalLight(const glm::vec3& direction, float intensity) {
  scene::Light light;
  light.type = scene::LightType::Directional;
  light.direction = glm::normalize(direction);
  light.intensity = intensity;
  return light;
}

glm::vec3 pixelRay(const math::ViewCamera& camera, uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
  const glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                      (float(y) + 0.5f) / float(height) * 2.0f - 1.0f);
  const glm::vec4 far = glm::inverse(camera.viewProjection()) * glm::vec4(ndc, 1.0f, 1.0f);
  return glm::normalize(glm::vec3(far) / far.w - camera.eye);
}

glm::vec3 sampleCube(const CubeRgba32f& cube, const glm::vec3& direction) {
  const math::CubeCoord coord = math::cubeCoordFromDirection(direction);
  const ImageRgba32f& face = cube.faces[uint32_t(coord.face)];
  const float u = coord.s * float(cube.size) - 0.5f, v = coord.t * float(cube.size) - 0.5f;
  const float x0 = std::floor(u), y0 = std::floor(v);
  const float fx = u - x0, fy = v - y0;
  auto texel = [&](float x, float y) {
    const auto cx = uint32_t(std::clamp(x, 0.0f, float(cube.size - 1)));
    const auto cy = uint32_t(std::clamp(y, 0.0f, float(cube.size - 1)));
    const float* p = face.at(cx, cy);
    return glm::vec3(p[0], p[1], p[2]);
  };
  return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
         fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

glm::vec2 projectToPixel(const math::ViewCamera& camera, const glm::vec3& point, uint32_t width,
                         uint32_t height) {
  const glm::vec4 clip = camera.viewProjection() * glm::vec4(point, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * float(width), (ndc.y + 1.0f) * 0.5f * float(height)};
}

}  // namespace prism::test
