// Six-view capture on lavapipe with validation: orientation through texture(samplerCube,
// d) at 1,000 random directions, goldens of the default scene's faces with an analytic
// check of each face's wall colour, layered (one pass) == per-face; a captured probe sees
// procedural patterns and alpha cut-outs as the forward pass draws them. (Multiview capture
// is not checked here: lavapipe 22.3 renders every view into layer 0, see
// passes/cubemap_capture.hpp.)
#include <glm/geometric.hpp>

#include <cmath>
#include <functional>

#include "cube_probe.hpp"
#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "image_diff.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/material.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/try.hpp"
#include "vk/commands.hpp"

namespace prism {
namespace {

class CubemapCaptureTest : public test::GpuTest {
 protected:
  void SetUp() override {
    test::GpuTest::SetUp();
    auto capture = passes::CubemapCapture::create(context());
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
    const graph::TextureDesc desc = graph::TextureDesc::cube(graph::kRadianceFormat, size);
    auto cube = graph::createFloatTexture(state(), desc, {}, "test.captured_cube");
    EXPECT_TRUE(cube.ok());
    graph::FrameGraph graph;
    capture_->add(graph, scene ? scene->view() : SceneView{}, settings,
                  graph.importTexture("cube", graph::importRested(*cube, desc)));
    const Status compiled = graph.compile(*resources_);
    EXPECT_TRUE(compiled.ok()) << compiled.error().message;
    const Status executed = graph::executeOneShot(state(), graph, *resources_, "test.capture");
    EXPECT_TRUE(executed.ok()) << executed.error().message;
    return std::move(cube).value();
  }

  std::unique_ptr<passes::CubemapCapture> capture_;
  std::unique_ptr<graph::GraphResources> resources_;
};

TEST_F(CubemapCaptureTest, AbsurdSettingsFailTheCompileNamingThePass) {
  const graph::TextureDesc desc = graph::TextureDesc::cube(graph::kRadianceFormat, 8);
  auto cube = graph::createFloatTexture(state(), desc, {}, "test.unused_cube");
  ASSERT_TRUE(cube.ok());
  struct Case {
    passes::CaptureMode mode;
    glm::vec3 probe;
    float near, far;
    const char *pass, *problem;
  };
  const Case cases[] = {
      {passes::CaptureMode::Layered,
       {NAN, 0, 0},
       0.05f,
       100.0f,
       "capture.layered",
       "probe position is not finite"},
      {passes::CaptureMode::PerFace, {0, INFINITY, 0}, 0.05f, 100.0f, "capture.face0", "not finite"},
      {passes::CaptureMode::Layered, {0, 0, 0}, 0.0f, 100.0f, "capture.layered", "expected 0 < near < far"},
      {passes::CaptureMode::Layered, {0, 0, 0}, 1.0f, 0.5f, "capture.layered", "expected 0 < near < far"},
  };
  for (const Case& c : cases) {
    passes::CaptureSettings settings;
    settings.mode = c.mode;
    settings.probe = c.probe;
    settings.near = c.near;
    settings.far = c.far;
    graph::FrameGraph graph;
    capture_->add(graph, SceneView{}, settings,
                  graph.importTexture("cube", graph::importRested(*cube, desc)));
    const Status compiled = graph.compile(*resources_);
    ASSERT_FALSE(compiled.ok()) << c.problem;
    EXPECT_NE(compiled.error().message.find("1 frame graph error"), std::string::npos)
        << compiled.error().message;  // once, not once per face
    EXPECT_NE(compiled.error().message.find(std::string("pass '") + c.pass + "'"), std::string::npos)
        << compiled.error().message;
    EXPECT_NE(compiled.error().message.find(c.problem), std::string::npos) << compiled.error().message;
  }
}

TEST_F(CubemapCaptureTest, SamplingTheCaptureAtDReturnsDirectionD) {
  constexpr uint32_t kSize = 32;
  for (const auto mode : {passes::CaptureMode::Layered, passes::CaptureMode::PerFace}) {
    passes::CaptureSettings settings;
    settings.sky = passes::CaptureSky::Direction;
    settings.mode = mode;
    const vk::Image cube = capture(nullptr, settings, kSize);
    const auto directions = test::randomUnitDirections(1000, 21);
    auto samples = test::sampleCube(state(), cube, directions);
    ASSERT_TRUE(samples.ok()) << samples.error().message;
    const float worst = test::worstDirectionError(directions, *samples);
    EXPECT_LT(worst, 2.0f / kSize) << "mode " << uint32_t(mode) << ": worst error " << worst;
    std::cout << "[ prism    ] mode " << uint32_t(mode) << " worst direction error " << worst / (2.0f / kSize)
              << " texels\n";
  }
}

TEST_F(CubemapCaptureTest, LayeredAndPerFaceAgreeOnTheDefaultScene) {
  auto scene = scene::GpuScene::upload(context(), scene::defaultScene());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  passes::CaptureSettings settings;
  settings.mode = passes::CaptureMode::Layered;
  const vk::Image layered = capture(&*scene, settings, 64);
  settings.mode = passes::CaptureMode::PerFace;
  const vk::Image perFace = capture(&*scene, settings, 64);
  for (uint32_t face = 0; face < 6; ++face) {
    auto a = graph::readFloatTexture(state(), layered, 0, face);
    auto b = graph::readFloatTexture(state(), perFace, 0, face);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->pixels, b->pixels) << "face " << face;
  }
}

TEST_F(CubemapCaptureTest, DefaultSceneFacesMatchGoldensAndTheirWalls) {
  auto scene = scene::GpuScene::upload(context(), scene::defaultScene());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const vk::Image cube = capture(&*scene, {}, 64);
  // The wall straight ahead of each face: +X red, -X green, +Y blue, -Y cyan, +Z magenta, -Z yellow.
  const glm::vec3 walls[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}, {1, 1, 0}};
  for (uint32_t face = 0; face < 6; ++face) {
    auto image = graph::readFloatTexture(state(), cube, 0, face);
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

#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "math/procedural.hpp"
#include "prism/scene/gltf_loader.hpp"
#include "scene/mesh_builder.hpp"

namespace prism {
namespace {

TEST_F(CubemapCaptureTest, CapturesATexturedGltfScene) {
  // An 8 m quad 2 m in front of the probe (towards -Z), textured red | green along +u.
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test::testOutputDir()) / "gltf_capture";
  fs::create_directories(dir);
  ImageRgba32f texture = ImageRgba32f::filled(2, 1, 1, 0, 0);
  texture.at(1, 0)[0] = 0.0f;
  texture.at(1, 0)[1] = 1.0f;
  ASSERT_TRUE(writePng(dir / "halves.png", texture).ok());
  const float positions[] = {-4, -4, -2, 4, -4, -2, 4, 4, -2, -4, 4, -2};
  const float uvs[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::ofstream bin(dir / "quad.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(positions), sizeof(positions));
  bin.write(reinterpret_cast<const char*>(uvs), sizeof(uvs));
  bin.write(reinterpret_cast<const char*>(indices), sizeof(indices));
  bin.close();
  std::ofstream(dir / "quad.gltf")
      << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "textures": [{"source": 0, "sampler": 0}], "samplers": [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071}],
    "images": [{"uri": "halves.png"}], "buffers": [{"uri": "quad.bin", "byteLength": 92}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 80}, {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-4, -4, -2], "max": [4, 4, -2]},
                  {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC2"},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
  auto loaded = scene::loadGltf(dir / "quad.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto gpu = scene::GpuScene::upload(context(), *loaded);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  passes::CaptureSettings settings;
  settings.probe = glm::vec3(0.0f);
  const vk::Image cube = capture(&*gpu, settings, 32);
  auto face = graph::readFloatTexture(state(), cube, 0, 5);  // -Z: s grows towards -X
  ASSERT_TRUE(face.ok());
  const float* towardsPlusX = face->at(8, 16);    // u > 0.5 on the quad: green
  const float* towardsMinusX = face->at(24, 16);  // u < 0.5: red
  EXPECT_GT(towardsPlusX[1], 4.0f * towardsPlusX[0]) << towardsPlusX[0] << " " << towardsPlusX[1];
  EXPECT_GT(towardsMinusX[0], 4.0f * towardsMinusX[1]) << towardsMinusX[0] << " " << towardsMinusX[1];
  // The sky (black) shows in the opposite direction.
  auto back = graph::readFloatTexture(state(), cube, 0, 4);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->at(16, 16)[0], 0.0f);
}

TEST_F(CubemapCaptureTest, CapturedProbeSeesProceduralAndAlphaMaskedSurfaces) {
  // Towards -Z: a procedural checker (white / black, 4 cells per unit) on a quad 1 unit
  // away. Towards +Z: a white quad alpha-masked by a 2 x 2 texture (two texels cut out):
  // the blue sky shows through those.
  scene::Scene scene;
  scene::Material checker;
  checker.procedural = {scene::Pattern::Checker, glm::vec3(1.0f), glm::vec3(0.0f), 4.0f, 1};
  scene::Material masked;
  masked.alphaMode = scene::AlphaMode::Mask;
  masked.baseColorTexture.texture = 0;
  ImageRgba32f alpha = ImageRgba32f::filled(2, 2, 1, 1, 1, 0.9f);
  alpha.at(1, 0)[3] = alpha.at(0, 1)[3] = 0.2f;
  scene.images.push_back(alpha);
  const auto nearest = scene::Filter::Nearest;
  scene.textures.push_back({0, nearest, nearest, nearest});
  scene.materials = {checker, masked};
  scene::MeshBuilder builder(scene);
  builder.quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0);  // object z = 0: the checker's z cell is exact
  builder.finish("checker", glm::translate(glm::mat4(1.0f), {0, 0, -1}));
  builder.quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 1);
  builder.finish("masked", glm::translate(glm::mat4(1.0f), {0, 0, 1}));
  auto gpu = scene::GpuScene::upload(context(), scene);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  passes::CaptureSettings settings;
  settings.skyColor = {0.0f, 0.0f, 1.0f, 1.0f};
  const vk::Image cube = capture(&*gpu, settings, 64);

  std::vector<glm::vec3> directions;
  std::vector<bool> white;
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 p((i - 3.5f) * 0.25f, (j - 3.5f) * 0.25f, 0.0f);  // cell centres
      directions.push_back(glm::vec3(p.x, p.y, -1.0f));
      white.push_back(math::patternValue(1, p * 4.0f, 1) < 0.5f);
    }
  }
  const glm::vec2 quadrants[] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {-0.5f, 0.5f}, {0.5f, 0.5f}};
  for (const glm::vec2& q : quadrants) directions.push_back(glm::vec3(q, 1.0f));
  auto samples = test::sampleCube(state(), cube, directions);
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  for (size_t k = 0; k < white.size(); ++k) {
    const glm::vec4 c = (*samples)[k];
    if (white[k]) {
      EXPECT_GT(c.r, 0.2f) << "checker cell " << k;
    } else {
      EXPECT_LT(c.r, 1e-3f) << "checker cell " << k;
    }
  }
  for (size_t q = 0; q < 4; ++q) {
    const glm::vec4 c = (*samples)[white.size() + q];
    const bool cut = q == 1 || q == 2;  // texels (1, 0) and (0, 1)
    if (cut) {
      EXPECT_LT(glm::length(glm::vec3(c) - glm::vec3(0, 0, 1)), 1e-3f) << "quadrant " << q << ": the sky";
    } else {
      EXPECT_GT(c.r, 0.2f) << "quadrant " << q << ": the white quad";
      EXPECT_NEAR(c.r, c.b, 1e-3f) << "quadrant " << q;
    }
  }
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

// Captures `view` into a `size` cube in one submission, with the host's `before` and
// `after` commands around the graph; returns the +X face.
Result<ImageRgba32f> captureWithHostCommands(vk::ContextState& state, graph::GraphResources& resources,
                                             const passes::CubemapCapture& capture, const SceneView& view,
                                             uint32_t size,
                                             const std::function<void(VkCommandBuffer)>& before,
                                             const std::function<void(VkCommandBuffer)>& after = {}) {
  const graph::TextureDesc desc = graph::TextureDesc::cube(graph::kRadianceFormat, size);
  PRISM_TRY_ASSIGN(vk::Image cube, graph::createFloatTexture(state, desc, {}, "test.captured_cube"));
  graph::FrameGraph graph;
  capture.add(graph, view, {}, graph.importTexture("cube", graph::importRested(cube, desc)));
  PRISM_TRY(graph.compile(resources));
  Status executed;
  PRISM_TRY(vk::submitOneShot(state, "test.host_commands", [&](VkCommandBuffer commands) {
    before(commands);
    executed = graph.execute(resources, commands);
    if (after) after(commands);
  }));
  PRISM_TRY(executed);
  return graph::readFloatTexture(state, cube, 0, 0);
}

// Host-fed geometry is barriered by the graph: the host rewrites a material with a
// transfer recorded just before the graph, in the same command buffer, and says so in the
// view's bufferState. The capture sees the new material, and synchronization validation
// sees the transfer ordered before the capture's reads (it reports a read-after-write
// hazard when the buffers are not imported).
TEST_F(CubemapCaptureTest, HostWritesToSceneBuffersRecordedBeforeTheGraphAreWaitedFor) {
  const scene::Scene room = scene::defaultScene();
  auto gpu = scene::GpuScene::upload(context(), room);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  SceneView view = gpu->view();
  view.bufferState = stateAfter(accessInfo(Access::TransferDst));
  Material green = room.materials[0];  // the +X wall, red until now
  green.baseColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  green.emissive = glm::vec3(0.0f, 4.0f, 0.0f);
  const GpuMaterial packed = packMaterial(green);

  constexpr uint32_t kSize = 16;
  auto face =
      captureWithHostCommands(state(), *resources_, *capture_, view, kSize, [&](VkCommandBuffer commands) {
        state().vk.vkCmdUpdateBuffer(commands, view.materials.buffer, 0, sizeof(packed), &packed);
      });
  ASSERT_TRUE(face.ok()) << face.error().message;
  const float* centre = face->at(kSize / 2, kSize / 2);
  EXPECT_GT(centre[1], 3.0f) << "the +X wall shows the host's new material";
  EXPECT_LT(centre[0], 0.1f);
}

// Scene images are imported too: the host clears the white texel every untextured
// material samples to green just before the graph and leaves it in TRANSFER_DST_OPTIMAL,
// as its SceneImage says. The graph moves it to SHADER_READ_ONLY_OPTIMAL for the capture
// and back; the red +X wall loses its red.
TEST_F(CubemapCaptureTest, HostWritesToSceneImagesRecordedBeforeTheGraphAreWaitedFor) {
  auto gpu = scene::GpuScene::upload(context(), scene::defaultScene());
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  SceneView view = gpu->view();
  ASSERT_EQ(view.images.size(), 2u) << "the room has no textures: the white texel and the white voxel";
  std::vector<SceneImage> images(view.images.begin(), view.images.end());
  const ResourceState cleared{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                              VK_ACCESS_2_TRANSFER_WRITE_BIT};
  images[0].state = cleared;
  view.images = images;

  constexpr uint32_t kSize = 16;
  const VkImageSubresourceRange whole{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  auto face = captureWithHostCommands(
      state(), *resources_, *capture_, view, kSize,
      [&](VkCommandBuffer commands) {
        vk::imageBarrier(state(), commands, images[0].image, whole,
                         {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0}, cleared);
        const VkClearColorValue green{{0.0f, 1.0f, 0.0f, 1.0f}};
        state().vk.vkCmdClearColorImage(commands, images[0].image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                        &green, 1, &whole);
      },
      [&](VkCommandBuffer commands) {  // the graph left it as the host said; the host puts it back
        vk::imageBarrier(state(), commands, images[0].image, whole, cleared,
                         {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
      });
  ASSERT_TRUE(face.ok()) << face.error().message;
  const float* centre = face->at(kSize / 2, kSize / 2);
  EXPECT_LT(centre[0], 0.01f) << "red x green texel";
  EXPECT_GT(centre[1], 0.0f);
}

}  // namespace
}  // namespace prism
