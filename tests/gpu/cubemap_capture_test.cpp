// Six-view capture on lavapipe with validation: orientation through texture(samplerCube,
// d) at 1,000 random directions, goldens of the default scene's faces with an analytic
// check of each face's wall colour. (Multiview capture is not checked here: lavapipe
// 22.3 renders every view into layer 0, see passes/cubemap_capture.hpp.)
#include <glm/geometric.hpp>

#include "cube_probe.hpp"
#include "gpu_fixture.hpp"
#include "image_diff.hpp"
#include "passes/cubemap_capture.hpp"
#include "prism/graph/graph_resources.hpp"
#include "scene/default_scene.hpp"
#include "vk/texture_io.hpp"

namespace prism {
namespace {

class CubemapCaptureTest : public test::GpuTest {
 protected:
  void SetUp() override {
    test::GpuTest::SetUp();
    auto capture = passes::CubemapCapture::create(state());
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    capture_ = std::make_unique<passes::CubemapCapture>(std::move(capture).value());
    resources_ = std::make_unique<graph::GraphResources>(context());
  }
  void TearDown() override {
    resources_.reset();
    capture_.reset();
    test::GpuTest::TearDown();
  }

  vk::Image capture(const scene::GpuScene* scene, const passes::CaptureSettings& settings, uint32_t size) {
    const graph::TextureDesc desc = graph::TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, size);
    auto cube = vk::createRgba16fTexture(state(), desc, {}, "test.captured_cube");
    EXPECT_TRUE(cube.ok());
    graph::FrameGraph graph;
    capture_->add(graph, scene, settings, graph.importTexture("cube", vk::importRested(*cube, desc)));
    const Status compiled = graph.compile(*resources_);
    EXPECT_TRUE(compiled.ok()) << compiled.error().message;
    Status executed;
    EXPECT_TRUE(vk::submitOneShot(state(), "test.capture", [&](VkCommandBuffer cmd) {
                  executed = graph.execute(*resources_, cmd);
                }).ok());
    EXPECT_TRUE(executed.ok()) << executed.error().message;
    return std::move(cube).value();
  }

  std::unique_ptr<passes::CubemapCapture> capture_;
  std::unique_ptr<graph::GraphResources> resources_;
};

TEST_F(CubemapCaptureTest, SamplingTheCaptureAtDReturnsDirectionD) {
  constexpr uint32_t kSize = 32;
  passes::CaptureSettings settings;
  settings.sky = passes::CaptureSky::Direction;
  const vk::Image cube = capture(nullptr, settings, kSize);
  const auto directions = test::randomUnitDirections(1000, 21);
  auto samples = test::sampleCube(state(), cube, directions);
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  const float worst = test::worstDirectionError(directions, *samples);
  EXPECT_LT(worst, 2.0f / kSize) << "worst error " << worst;
  std::cout << "[ prism    ] worst direction error " << worst / (2.0f / kSize) << " texels\n";
}

TEST_F(CubemapCaptureTest, DefaultSceneFacesMatchGoldensAndTheirWalls) {
  auto scene = scene::GpuScene::upload(state(), scene::defaultScene());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const vk::Image cube = capture(&*scene, {}, 64);
  // The wall straight ahead of each face: +X red, -X green, +Y blue, -Y cyan, +Z magenta, -Z yellow.
  const glm::vec3 walls[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}, {1, 1, 0}};
  for (uint32_t face = 0; face < 6; ++face) {
    auto image = vk::readRgba16f(state(), cube, 0, face);
    ASSERT_TRUE(image.ok());
    const float* centre = image->at(32, 32);
    for (int c = 0; c < 3; ++c) {
      if (walls[face][c] > 0.5f) {
        EXPECT_GT(centre[c], 3.0f * centre[(c + 1) % 3] * (1.0f - walls[face][(c + 1) % 3]) + 0.05f)
            << "face " << face << " channel " << c;
      } else {
        EXPECT_LT(centre[c], 0.25f) << "face " << face << " channel " << c;
      }
    }
    EXPECT_TRUE(test::matchesGolden(*image, "default_scene_face" + std::to_string(face)));
  }
}

}  // namespace
}  // namespace prism
