// Goldens of the forward pass: the showcase lit by the built-in room's probe, and a glTF
// scene (tests/data) with its own camera, both through the tonemap as prism-render writes
// them. The correctness tests are in forward_test.cpp and refraction_test.cpp.
#include "gpu_fixture.hpp"
#include "image_diff.hpp"
#include "render/offline_frame.hpp"
#include "scene/default_scene.hpp"
#include "scene/gpu_scene.hpp"
#include "scene/showcase_scene.hpp"

namespace prism {
namespace {

class ForwardGolden : public test::GpuTest {};

TEST_F(ForwardGolden, ShowcaseInTheRoomMatchesGolden) {
  auto renderer = render::OfflineRenderer::create(state());
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const scene::Scene showcase = scene::showcaseScene();
  const scene::Scene room = scene::defaultScene();
  auto showcaseGpu = scene::GpuScene::upload(state(), showcase);
  auto roomGpu = scene::GpuScene::upload(state(), room);
  ASSERT_TRUE(showcaseGpu.ok() && roomGpu.ok());
  render::EnvironmentSource source;
  source.kind = render::EnvironmentSource::Kind::Capture;
  source.captureScene = &*roomGpu;
  source.probe = room.probe;
  source.size = 64;
  render::FrameSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.forward.camera = math::sceneCamera(showcase.cameras.front(), 320.0f / 180.0f);
  auto frame = renderer->render(context(), *showcaseGpu, source, settings);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_TRUE(test::matchesGolden(frame->image, "forward_showcase"));
}

}  // namespace
}  // namespace prism
