// Goldens of the forward pass through the tonemap, as prism-render writes them, each lit
// by the built-in room's probe: the showcase, the classic local model, and a glTF scene
// (tests/data/materials_scene.gltf: a texture, gold, glass with volume absorption, an
// emissive cube, a sun and a spot). The correctness tests are in forward_test.cpp and
// refraction_test.cpp.
#include "gpu_fixture.hpp"
#include "image_diff.hpp"
#include "render/offline_frame.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/gpu_scene.hpp"
#include "scene/showcase_scene.hpp"

namespace prism {
namespace {

class ForwardGolden : public test::GpuTest {
 protected:
  // The scene from its first camera, `width` x `height`, in the room (a 64 probe).
  void expectGolden(const scene::Scene& scene, uint32_t width, uint32_t height, const std::string& golden) {
    auto renderer = render::OfflineRenderer::create(state());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    const scene::Scene room = scene::defaultScene();
    auto sceneGpu = scene::GpuScene::upload(state(), scene);
    auto roomGpu = scene::GpuScene::upload(state(), room);
    ASSERT_TRUE(sceneGpu.ok() && roomGpu.ok());
    render::EnvironmentSource source;
    source.kind = render::EnvironmentSource::Kind::Capture;
    source.captureScene = &*roomGpu;
    source.probe = room.probe;
    source.size = 64;
    render::FrameSettings settings;
    settings.width = width;
    settings.height = height;
    settings.forward.camera = math::sceneCamera(scene.cameras.front(), float(width) / float(height));
    auto frame = renderer->render(context(), *sceneGpu, source, settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_TRUE(test::matchesGolden(frame->image, golden));
  }
};

TEST_F(ForwardGolden, ShowcaseInTheRoomMatchesGolden) {
  expectGolden(scene::showcaseScene(), 320, 180, "forward_showcase");
}

TEST_F(ForwardGolden, ClassicModelMatchesGolden) {
  expectGolden(scene::classicScene(), 320, 120, "forward_classic");
}

TEST_F(ForwardGolden, SurfaceDetailMatchesGolden) {
  expectGolden(scene::surfaceDetailScene(), 320, 120, "forward_surface_detail");
}

TEST_F(ForwardGolden, GltfSceneMatchesGolden) {
  auto scene = scene::loadGltf(PRISM_TEST_DATA_DIR "/materials_scene.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->lights.size(), 2u);
  expectGolden(*scene, 320, 180, "forward_gltf_materials");
}

}  // namespace
}  // namespace prism
