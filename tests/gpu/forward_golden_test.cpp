// Goldens of the forward pass through the tonemap, as prism-render writes them, each lit
// by the built-in room's probe: the showcase, the classic local model, and a glTF scene
// (tests/data/materials_scene.gltf: a texture, gold, glass with volume absorption, an
// emissive cube, a sun and a spot), and one panel per texture technique. The correctness
// tests are in forward_test.cpp, refraction_test.cpp, surface_detail_test.cpp,
// displacement_test.cpp, parallax_block_test.cpp and texture_mapping_test.cpp.
#include "gpu_fixture.hpp"
#include "image_diff.hpp"
#include "prism/render/offline_frame.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gltf_loader.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/showcase_scene.hpp"
#include "prism/scene/techniques_scene.hpp"

namespace prism {
namespace {

class ForwardGolden : public test::GpuTest {
 protected:
  // The scene from its first camera, `width` x `height`, in the room (a 64 probe).
  void expectGolden(const scene::Scene& scene, uint32_t width, uint32_t height, const std::string& golden) {
    const ImageRgba32f image = renderInRoom(scene, width, height);
    EXPECT_TRUE(test::matchesGolden(image, golden));
  }

  ImageRgba32f renderInRoom(const scene::Scene& scene, uint32_t width, uint32_t height) {
    auto renderer = render::OfflineRenderer::create(context());
    EXPECT_TRUE(renderer.ok()) << renderer.error().message;
    if (!renderer.ok()) return {};
    const scene::Scene room = scene::defaultScene();
    auto sceneGpu = scene::GpuScene::upload(context(), scene);
    auto roomGpu = scene::GpuScene::upload(context(), room);
    EXPECT_TRUE(sceneGpu.ok() && roomGpu.ok());
    if (!sceneGpu.ok() || !roomGpu.ok()) return {};
    const render::EnvironmentSource source = render::EnvironmentSource::capture(*roomGpu, room.probe, 64);
    render::FrameSettings settings;
    settings.width = width;
    settings.height = height;
    settings.forward.camera = scene.cameras.front().viewCamera(float(width) / float(height));
    auto frame = renderer->render(context(), *sceneGpu, source, settings);
    EXPECT_TRUE(frame.ok()) << frame.error().message;
    return frame.ok() ? std::move(frame->image) : ImageRgba32f{};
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

// One golden per technique: the techniques grid at 96 x 96 pixels a panel, each panel
// compared on its own (tests/golden/technique_<name>.png).
TEST_F(ForwardGolden, EachTextureTechniquePanelMatchesItsGolden) {
  constexpr uint32_t kPanel = 96;
  const ImageRgba32f image = renderInRoom(scene::techniquesScene(), kPanel * scene::kTechniqueColumns,
                                          kPanel * scene::kTechniqueRows);
  ASSERT_EQ(image.width, kPanel * scene::kTechniqueColumns);
  for (const scene::TechniquePanel& panel : scene::techniquePanels()) {
    ImageRgba32f crop = ImageRgba32f::filled(kPanel, kPanel, 0, 0, 0, 0);
    for (uint32_t y = 0; y < kPanel; ++y) {
      for (uint32_t x = 0; x < kPanel; ++x) {
        const float* source = image.at(panel.column * kPanel + x, panel.row * kPanel + y);
        std::copy(source, source + 4, crop.at(x, y));
      }
    }
    EXPECT_TRUE(test::matchesGolden(crop, "technique_" + panel.name)) << panel.name;
  }
}

TEST_F(ForwardGolden, GltfSceneMatchesGolden) {
  auto scene = scene::loadGltf(PRISM_TEST_DATA_DIR "/materials_scene.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->lights.size(), 2u);
  expectGolden(*scene, 320, 180, "forward_gltf_materials");
}

}  // namespace
}  // namespace prism
