// Runtime probes on lavapipe (ibl::ProbeSet): a time-sliced cycle gives what a one-shot
// update of the same scene state gives, every frame in between reads the previous version
// bit for bit, a scene that moves every frame still completes a cycle every K frames with
// all six faces from the state at the cycle's start, and the forward pass blends local
// probes by the documented weights (math::blendProbes).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "prism/ibl/probe_set.hpp"
#include "prism/image/ktx2.hpp"
#include "prism/math/probe_blend.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "scene/mesh_builder.hpp"
#include "forward_scenes.hpp"
#include "test_cubes.hpp"
#include "tool_run.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism {
namespace {

using graph::FrameGraph;
using ibl::ProbeSet;
using ibl::ProbeWork;

constexpr uint32_t kSize = 16;  // faces of the test probes: 5 levels, a 12-item cycle
constexpr uint32_t kCycleItems = 6 + 1 + 4 + 1;

// A lit room: a floor, a red and a blue box, the capture's ceiling light.
scene::Scene room() {
  scene::Scene scene;
  const glm::vec4 colors[] = {{0.8f, 0.8f, 0.8f, 1.0f}, {0.9f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.2f, 0.9f, 1.0f}};
  for (const glm::vec4& color : colors) {
    scene::Material material;
    material.baseColor = color;
    scene.materials.push_back(material);
  }
  scene::MeshBuilder builder(scene);
  builder.quad({-3.0f, 0.0f, 3.0f}, {6.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -6.0f}, 0);
  builder.box({1.2f, 0.5f, 0.0f}, glm::vec3(0.4f), 1);
  builder.box({-1.0f, 0.4f, -1.0f}, glm::vec3(0.3f), 2);
  builder.finish("room");
  return scene;
}

ibl::ProbeSetDesc testSet(const char* name) {
  ibl::ProbeSetDesc desc;
  desc.name = name;
  desc.capacity = 2;
  desc.size = kSize;
  desc.irradianceSize = 8;
  desc.skyColor = {0.2f, 0.3f, 0.4f, 1.0f};
  return desc;
}

ibl::ProbeDesc roomProbe(ibl::ProbeUpdate update) {
  ibl::ProbeDesc probe;
  probe.position = {0.0f, 1.0f, 0.0f};
  probe.influence = {glm::vec3(-3.0f, -1.0f, -3.0f), glm::vec3(3.0f, 3.0f, 3.0f), 0.5f, 0.0f};
  probe.schedule.update = update;
  return probe;
}

// Every level of a probe's live specular cube and its irradiance cube, as floats.
struct ProbeContents {
  std::vector<std::vector<float>> specular;  // per level
  std::vector<float> irradiance;
  friend bool operator==(const ProbeContents&, const ProbeContents&) = default;
};

class ProbeSetTest : public test::ForwardRenderTest {
 protected:
  void SetUp() override {
    ForwardRenderTest::SetUp();
    resources_ = std::make_unique<graph::GraphResources>(context());
    auto gpu = scene::GpuScene::upload(context(), room());
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    gpu_ = std::make_unique<scene::GpuScene>(std::move(*gpu));
    draws_ = gpu_->draws();
  }
  void checkBlendWeights(const std::vector<math::ProbeInfluence>& extra);
  void TearDown() override {
    gpu_.reset();
    resources_.reset();
    ForwardRenderTest::TearDown();
  }

  SceneView view() const {
    SceneView view = gpu_->view();
    view.draws = draws_;
    return view;
  }

  std::unique_ptr<ProbeSet> makeSet(const ibl::ProbeSetDesc& desc, ibl::ProbeUpdate update) {
    auto set = ProbeSet::create(context(), desc);
    EXPECT_TRUE(set.ok()) << set.error().message;
    if (!set.ok()) return nullptr;
    auto probe = set->addProbe(roomProbe(update));
    EXPECT_TRUE(probe.ok()) << probe.error().message;
    // One item a frame under a budget of 1: deterministic, not wall time.
    for (uint32_t kind = 0; kind < ibl::kProbeWorkKinds; ++kind) set->scheduler().setCost(ProbeWork(kind), 1.0);
    return std::make_unique<ProbeSet>(std::move(*set));
  }

  // Runs frame `frame` of `set` and, when probe 0 has a version, reads what the forward
  // pass would read: its live cube, after this frame's work.
  std::optional<ProbeContents> runFrame(ProbeSet& set, uint64_t frame, double budget) {
    FrameGraph graph;
    const passes::LocalProbes local = set.add(graph, frame, view(), budget);
    std::vector<vk::Buffer> buffers;
    const uint32_t levels = graph.textureDesc(local.specular).mipLevels;
    if (!local.probes.empty()) {
      const uint32_t cube = local.probes[0].cube;
      for (uint32_t mip = 0; mip < levels; ++mip) buffers.push_back(readback(graph, local.specular, cube, mip));
      buffers.push_back(readback(graph, local.irradiance, cube, 0));
    }
    const Status compiled = graph.compile(*resources_);
    EXPECT_TRUE(compiled.ok()) << compiled.error().message;
    if (!compiled.ok()) return std::nullopt;
    const Status executed = graph::executeOneShot(state(), graph, *resources_, "probe_set_test.frame");
    EXPECT_TRUE(executed.ok()) << executed.error().message;
    if (buffers.empty() || !executed.ok()) return std::nullopt;
    // Radiance, as the forward pass reads it: half texels decoded, the stored scale undone.
    const bool half = graph.textureDesc(local.specular).format == VK_FORMAT_R16G16B16A16_SFLOAT;
    ProbeContents contents;
    for (const vk::Buffer& buffer : buffers) {
      std::vector<float>& values = contents.specular.emplace_back();
      if (half) {
        const auto* halves = reinterpret_cast<const uint16_t*>(buffer.mapped());
        // The copy wrote 8 bytes a texel into a buffer sized for 16.
        for (size_t i = 0; i < buffer.size() / sizeof(float); ++i)
          values.push_back(glm::unpackHalf1x16(halves[i]));
      } else {
        const auto* floats = reinterpret_cast<const float*>(buffer.mapped());
        values.assign(floats, floats + buffer.size() / sizeof(float));
      }
      for (size_t i = 0; i < values.size(); ++i)
        if (i % 4 != 3) values[i] /= local.scale;
    }
    contents.irradiance = std::move(contents.specular.back());
    contents.specular.pop_back();
    return contents;
  }

  // A pass copying the six faces of cube `cube`, mip `mip`, into a new host buffer.
  vk::Buffer readback(FrameGraph& graph, graph::Texture texture, uint32_t cube, uint32_t mip) {
    const uint32_t size = std::max(1u, graph.textureDesc(texture).width >> mip);
    auto buffer = vk::createBuffer(
        state(), {VkDeviceSize(6) * size * size * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
        "probe_set_test.readback");
    EXPECT_TRUE(buffer.ok());
    graph::ImportedBuffer host;
    host.buffer = buffer->get();
    host.desc = {buffer->size()};
    host.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    host.hasExit = true;
    host.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    struct Copy {
      graph::Texture cube;
      graph::Buffer host;
    };
    const graph::Subresource faces{mip, 1, 6 * cube, 6};
    graph.addPass<Copy>(
        "readback",
        [&](graph::Builder& b, Copy& d) {
          d.cube = b.read(texture, graph::Access::TransferSrc, faces);
          d.host = b.write(b.importBuffer("readback", host), graph::Access::TransferDst);
        },
        [this, faces, size](const Copy& d, graph::PassContext& pass) {
          VkBufferImageCopy region{};
          region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, faces.baseMip, faces.baseLayer, 6};
          region.imageExtent = {size, size, 1};
          state().vk.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.cube), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                            pass.buffer(d.host), 1, &region);
        });
    return std::move(*buffer);
  }

  // A fresh set updated whole in one frame from the scene as it is now.
  ProbeContents oneShot(const char* name) {
    std::unique_ptr<ProbeSet> set = makeSet(testSet(name), ibl::ProbeUpdate::OnDemand);
    set->updateNow(0);
    EXPECT_FALSE(runFrame(*set, 1, 0.0)) << "no version before the cycle's frame has passed";
    std::optional<ProbeContents> contents = runFrame(*set, 2, 0.0);
    EXPECT_TRUE(contents);
    return contents.value_or(ProbeContents{});
  }

  void moveRedBox(float x) { draws_[1].world[3][0] = x; }

  std::unique_ptr<graph::GraphResources> resources_;
  std::unique_ptr<scene::GpuScene> gpu_;
  std::vector<Draw> draws_;
};

// The largest difference relative to the value's own size (1e-3: half-float precision).
double relativeDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = a.size() == b.size() ? 0.0 : 1e9;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, std::abs(double(a[i]) - b[i]) / std::max(1e-3, std::abs(double(b[i]))));
  }
  return worst;
}

// A frame of linear radiance, diffuse from the irradiance cubes (what local probes hold).
render::FrameSettings linearFrame(uint32_t width, uint32_t height, const math::ViewCamera& camera) {
  render::FrameSettings frame;
  frame.width = width;
  frame.height = height;
  frame.forward.camera = camera;
  frame.forward.diffuse = passes::DiffuseSource::IrradianceCube;
  frame.tonemap.mapping = math::Tonemap::None;
  frame.linearOutput = true;
  return frame;
}

void expectClose(const ProbeContents& got, const ProbeContents& want, const std::string& what) {
  ASSERT_EQ(got.specular.size(), want.specular.size()) << what;
  for (size_t level = 0; level < got.specular.size(); ++level)
    EXPECT_LT(relativeDifference(got.specular[level], want.specular[level]), 1e-3) << what << ", level " << level;
  EXPECT_LT(relativeDifference(got.irradiance, want.irradiance), 1e-3) << what << ", irradiance";
}

TEST_F(ProbeSetTest, ASlicedCycleEqualsAOneShotUpdateAndFramesBetweenReadThePreviousVersion) {
  std::unique_ptr<ProbeSet> set = makeSet(testSet("sliced"), ibl::ProbeUpdate::OnDemand);
  ASSERT_TRUE(set);
  uint64_t frame = 1;
  for (; frame <= kCycleItems; ++frame) {
    EXPECT_FALSE(runFrame(*set, frame, 1.0)) << "frame " << frame << " read a probe with no version";
    EXPECT_EQ(set->planned().size(), 1u) << "one item a frame under the budget";
  }
  // The first version is live from the frame after its last item.
  moveRedBox(-0.5f);
  set->markDirty(0);
  const std::optional<ProbeContents> first = runFrame(*set, frame++, 1.0);
  ASSERT_TRUE(first);
  EXPECT_EQ(set->generation(0), 1u);
  for (; frame <= 2 * kCycleItems; ++frame) {
    const std::optional<ProbeContents> between = runFrame(*set, frame, 1.0);
    ASSERT_TRUE(between);
    EXPECT_EQ(set->state(0), ibl::ProbeState::Updating) << "frame " << frame;
    EXPECT_TRUE(*between == *first) << "frame " << frame << " read a half-updated probe";
  }
  const std::optional<ProbeContents> second = runFrame(*set, frame, 1.0);
  ASSERT_TRUE(second);
  EXPECT_EQ(set->generation(0), 2u);
  EXPECT_EQ(set->state(0), ibl::ProbeState::Live);
  EXPECT_GT(relativeDifference(second->specular[0], first->specular[0]), 0.1) << "the moved box shows";
  expectClose(*second, oneShot("one_shot"), "sliced against one-shot");
}

TEST_F(ProbeSetTest, TimestampsOfEveryWorkItemFeedTheCostModel) {
  std::unique_ptr<ProbeSet> set = makeSet(testSet("timed"), ibl::ProbeUpdate::OnDemand);
  ASSERT_TRUE(set);
  resources_->enableTimestamps(true);
  set->updateNow(0);
  runFrame(*set, 1, 0.0);
  ASSERT_EQ(set->planned().size(), kCycleItems);
  auto timings = resources_->passTimings();
  ASSERT_TRUE(timings.ok()) << timings.error().message;
  set->measured(*timings);
  const ibl::ProbeScheduler& scheduler = set->scheduler();
  for (const ibl::ProbeWorkItem& item : set->planned()) {
    // Each item's passes are named for it; their sum is now its cost (it was set to 1 ms).
    double sum = 0.0;
    const std::string prefix = "timed." + std::string(item.kind == ProbeWork::CaptureFace      ? "face"
                                                      : item.kind == ProbeWork::MipChain       ? "mips"
                                                      : item.kind == ProbeWork::PrefilterLevel ? "level"
                                                                                               : "irradiance") +
                               ".p0." + std::to_string(item.index) + "/";
    for (const graph::PassTiming& timing : *timings) {
      if (timing.pass.rfind(prefix, 0) == 0) sum += timing.milliseconds;
    }
    EXPECT_GT(sum, 0.0) << prefix << " has no timed pass";
    if (item.kind != ProbeWork::CaptureFace) {  // the faces share one cost: a mean over them
      EXPECT_DOUBLE_EQ(scheduler.cost(item), sum) << prefix;
    }
    EXPECT_NE(scheduler.cost(item), 1.0) << prefix << " kept its set cost";
  }
}

TEST_F(ProbeSetTest, AMovingSceneCompletesACycleEveryKFramesFromTheStateAtItsStart) {
  std::unique_ptr<ProbeSet> set = makeSet(testSet("moving"), ibl::ProbeUpdate::EveryNFrames);
  ASSERT_TRUE(set);
  const auto boxAt = [](uint64_t frame) { return -1.5f + 0.1f * float(frame); };
  std::vector<std::pair<uint64_t, ProbeContents>> versions;  // snapshot frame, the version
  for (uint64_t frame = 1; frame <= 3 * kCycleItems + 1; ++frame) {
    moveRedBox(boxAt(frame));
    const uint64_t before = set->generation(0);
    const uint64_t snapshot = set->scheduler().snapshotFrame(0);
    std::optional<ProbeContents> live = runFrame(*set, frame, 1.0);
    // K = the cycle's cost over the budget: 12 items, one a frame.
    EXPECT_EQ(set->generation(0), (frame - 1) / kCycleItems) << "frame " << frame;
    if (set->generation(0) != before) versions.push_back({snapshot, std::move(*live)});
  }
  ASSERT_EQ(versions.size(), 3u);
  for (const auto& [snapshot, version] : versions) {
    EXPECT_EQ((snapshot - 1) % kCycleItems, 0u) << "a cycle starts where the last one ended";
    moveRedBox(boxAt(snapshot));
    const ProbeContents reference = oneShot(("at" + std::to_string(snapshot)).c_str());
    // Level 0 is the capture: all six faces show the box where it was at the snapshot.
    EXPECT_LT(relativeDifference(version.specular[0], reference.specular[0]), 1e-3) << "snapshot " << snapshot;
  }
}

// Three constant cube arrays: local probe 0 red, probe 1 green; the global probe blue.
// Light is linear in the environment, so a pixel's r, g, b over their sum are the
// weights of probe 0, probe 1 and the global probe, whatever the material reflects; a
// white metal reflects a constant environment whole (the furnace test), so the sum
// itself is 1 where the weights are normalised.
// `extra` probes beyond the two are black and must weigh nothing on the tested floor.
void ProbeSetTest::checkBlendWeights(const std::vector<math::ProbeInfluence>& extra) {
  scene::Scene scene;
  scene.materials.push_back({});
  scene.materials[0].baseColor = glm::vec4(1.0f);
  scene.materials[0].metallic = 1.0f;
  scene.materials[0].roughness = 0.6f;
  scene::MeshBuilder builder(scene);
  builder.quad({-3.0f, 0.0f, 1.0f}, {6.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -2.0f}, 0);
  builder.finish("floor");
  auto gpu = scene::GpuScene::upload(context(), scene);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;

  std::vector<math::ProbeInfluence> influences = {
      {{-2.5f, -1.0f, -2.0f}, {0.8f, 2.0f, 2.0f}, 0.5f, 0.0f},
      {{-0.8f, -1.0f, -2.0f}, {2.5f, 2.0f, 2.0f}, 0.5f, 0.0f}};
  influences.insert(influences.end(), extra.begin(), extra.end());
  graph::TextureDesc arrayDesc = graph::TextureDesc::cube(graph::kRadianceFormat, 4);
  arrayDesc.layers = 6 * uint32_t(influences.size());
  std::vector<ImageRgba32f> radiance, irradiance;
  for (uint32_t layer = 0; layer < arrayDesc.layers; ++layer) {
    const glm::vec3 color = layer < 6 ? glm::vec3(1, 0, 0) : layer < 12 ? glm::vec3(0, 1, 0) : glm::vec3(0.0f);
    radiance.push_back(ImageRgba32f::filled(4, 4, color.r, color.g, color.b));
    const glm::vec3 e = float(M_PI) * color;
    irradiance.push_back(ImageRgba32f::filled(4, 4, e.r, e.g, e.b));
  }
  auto specularArray = graph::createFloatTexture(state(), arrayDesc, radiance, "test.local_specular");
  auto irradianceArray = graph::createFloatTexture(state(), arrayDesc, irradiance, "test.local_irradiance");
  ASSERT_TRUE(specularArray.ok() && irradianceArray.ok());

  render::FrameSettings frame =
      linearFrame(96, 48, math::lookAtCamera({0.0f, 3.0f, 2.0f}, glm::vec3(0.0f), 1.1f, 2.0f, 0.1f, 20.0f));
  frame.localProbes = [&](FrameGraph& graph) {
    passes::LocalProbes local;
    local.specular = graph.importTexture("local_specular", graph::importRested(*specularArray, arrayDesc));
    local.irradiance = graph.importTexture("local_irradiance", graph::importRested(*irradianceArray, arrayDesc));
    for (uint32_t i = 0; i < influences.size(); ++i) local.probes.push_back({influences[i], {}, false, {}, {}, i});
    return local;
  };
  const CubeRgba32f blue = test::uniformCube(8, glm::vec3(0.0f, 0.0f, 1.0f));
  render::EnvironmentSource source;
  source.cube = &blue;
  auto rendered = renderer().render(context(), *gpu, source, frame);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message;

  uint32_t onlyFirst = 0, overlap = 0, outside = 0;
  double worst = 0.0;
  for (uint32_t y = 0; y < frame.height; ++y) {
    for (uint32_t x = 0; x < frame.width; ++x) {
      const glm::vec3 ray = test::pixelRay(frame.forward.camera, x, y, frame.width, frame.height);
      const float t = -frame.forward.camera.eye.y / ray.y;
      const glm::vec3 point = frame.forward.camera.eye + t * ray;
      if (!(t > 0.0f) || std::abs(point.x) > 2.9f || std::abs(point.z) > 0.9f) continue;  // off the floor
      const float* p = rendered->image.at(x, y);
      const float sum = p[0] + p[1] + p[2];
      ASSERT_NEAR(sum, 1.0f, 0.03f) << "pixel " << x << "," << y << ": weights that do not sum to 1";
      const math::ProbeBlend want = math::blendProbes(influences, point);
      float wantWeight[2] = {0.0f, 0.0f};
      for (uint32_t i = 0; i < want.count; ++i) {
        ASSERT_LT(want.probe[i], 2u) << "the extra probes reach the tested floor";
        wantWeight[want.probe[i]] = want.weight[i];
      }
      const glm::vec3 got(p[0] / sum, p[1] / sum, p[2] / sum);
      const glm::vec3 expected(wantWeight[0], wantWeight[1], want.environment);
      // A pixel's centre and the point its fragment shades differ by under a pixel's
      // footprint: the weights change by at most 2 per metre over the blend distance.
      worst = std::max(worst, double(glm::length(got - expected)));
      EXPECT_LT(glm::length(got - expected), 0.05f) << "pixel " << x << "," << y << " at x " << point.x;
      if (want.count == 1 && want.probe[0] == 0 && want.weight[0] == 1.0f) {
        ++onlyFirst;
        EXPECT_EQ(p[1], 0.0f) << "inside probe 0 alone, probe 1 leaks in";
        EXPECT_EQ(p[2], 0.0f) << "inside probe 0 alone, the global probe leaks in";
      }
      if (want.count == 2) ++overlap;
      if (want.count == 0) {
        ++outside;
        EXPECT_EQ(p[0] + p[1], 0.0f) << "outside every box a local probe leaks in";
      }
    }
  }
  EXPECT_GT(onlyFirst, 50u);
  EXPECT_GT(overlap, 50u);
  EXPECT_GT(outside, 20u);
  std::printf("blend: worst weight difference %.4f (%u pixels in probe 0 alone, %u in the overlap, %u outside)\n",
              worst, onlyFirst, overlap, outside);
}

TEST_F(ProbeSetTest, TheForwardPassBlendsLocalProbesByTheDocumentedWeights) { checkBlendWeights({}); }

// Five probes overlap the floor's bounds (three only past the tested part of it): the floor
// searches every probe of the frame instead of its list, with the same weights.
TEST_F(ProbeSetTest, ADrawThatMoreThanFourProbesOverlapBlendsByTheSameWeights) {
  const math::ProbeInfluence edge{{2.95f, -1.0f, -2.0f}, {5.0f, 2.0f, 2.0f}, 0.5f, 0.0f};
  checkBlendWeights({edge, edge, edge});
}

// prism-bake's folder loaded as a static local probe lights a scene as the bake's own
// environment does as the global probe (the renderer prefilters it with the bake's passes
// and defaults).
TEST_F(ProbeSetTest, AStaticProbeFromABakeFolderShadesLikeTheBakeThatWroteIt) {
  const std::filesystem::path city = "/usr/share/blender/datafiles/studiolights/world/city.exr";
  ASSERT_TRUE(std::filesystem::exists(city)) << city << " is missing: third_party/install-deps.sh installs blender-data";
  const std::filesystem::path folder = std::filesystem::path(testing::TempDir()) / "probe_set_static_bake";
  std::filesystem::remove_all(folder);
  const test::ToolRun baked = test::runTool(PRISM_BAKE_PATH, "--env " + city.string() + " --size 32 --out " +
                                                                 folder.string());
  ASSERT_EQ(baked.exitCode, 0) << baked.output;
  auto probe = ibl::loadBakedProbe(folder);
  ASSERT_TRUE(probe.ok()) << probe.error().message;

  ibl::ProbeSetDesc desc = testSet("static");
  desc.size = 32;
  desc.irradianceSize = 32;
  desc.storage = ibl::CubeStorage::float32();  // the bake's texels exactly (a half set below)
  auto set = ProbeSet::create(context(), desc);
  ASSERT_TRUE(set.ok()) << set.error().message;
  ibl::ProbeDesc everywhere;
  everywhere.influence = {glm::vec3(-50.0f), glm::vec3(50.0f), 0.0f, 0.0f};
  auto tooSmall = set->addStaticProbe(everywhere, {{probe->specular.begin() + 1, probe->specular.end()}, {}});
  ASSERT_FALSE(tooSmall.ok());
  EXPECT_NE(tooSmall.error().message.find("16 wide with 5 levels; the set's is 32 with 6 (bake it at --size 32)"),
            std::string::npos)
      << tooSmall.error().message;
  ASSERT_TRUE(set->addStaticProbe(everywhere, *probe).ok());
  EXPECT_EQ(set->state(0), ibl::ProbeState::Live);

  scene::Scene spheres;
  scene::MeshBuilder builder(spheres);
  const float roughness[] = {0.0f, 0.4f, 0.9f};
  for (uint32_t i = 0; i < 3; ++i) {
    scene::Material material;
    material.baseColor = glm::vec4(0.9f, 0.7f, 0.5f, 1.0f);
    material.metallic = i == 2 ? 0.0f : 1.0f;  // the last one mostly diffuse: the irradiance
    material.roughness = roughness[i];
    spheres.materials.push_back(material);
    builder.sphere({1.1f * (float(i) - 1.0f), 0.0f, 0.0f}, 0.5f, 24, 48, i);
  }
  builder.finish("spheres");
  auto gpu = scene::GpuScene::upload(context(), spheres);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  render::FrameSettings frame =
      linearFrame(96, 40, math::lookAtCamera({0.0f, 0.3f, 3.0f}, glm::vec3(0.0f), 0.8f, 2.4f, 0.1f, 20.0f));
  // The bake's own environment: level 0 of its chain, float32 in the KTX2 file (its
  // environment.exr is resampled into OpenEXR's cube layout, whose texel centres differ).
  render::EnvironmentSource bakedEnvironment;
  bakedEnvironment.cube = &probe->specular[0];
  auto asBaked = renderer().render(context(), *gpu, bakedEnvironment, frame);
  ASSERT_TRUE(asBaked.ok()) << asBaked.error().message;

  const CubeRgba32f black = test::uniformCube(32, glm::vec3(0.0f));
  render::EnvironmentSource none;
  none.cube = &black;
  // The float32 set as the bake; a half set pre-exposed at 1/16 within half's precision.
  desc.name = "static_half";
  desc.storage = {VK_FORMAT_R16G16B16A16_SFLOAT, 1.0f / 16.0f};
  auto halfSet = ProbeSet::create(context(), desc);
  ASSERT_TRUE(halfSet.ok()) << halfSet.error().message;
  ASSERT_TRUE(halfSet->addStaticProbe(everywhere, *probe).ok());
  desc.name = "static_too_bright";
  desc.storage.scale = 1.0e6f;  // the city's sun past 65,504
  auto brightSet = ProbeSet::create(context(), desc);
  ASSERT_TRUE(brightSet.ok()) << brightSet.error().message;
  auto tooBright = brightSet->addStaticProbe(everywhere, *probe);
  ASSERT_FALSE(tooBright.ok());
  EXPECT_NE(tooBright.error().message.find("past the set's storage"), std::string::npos)
      << tooBright.error().message;
  for (auto [shown, limit] : {std::pair{&*set, 1e-4}, std::pair{&*halfSet, 2e-3}}) {
    frame.localProbes = [&, shown = shown](FrameGraph& graph) {
      return shown->add(graph, 1, gpu->view(), 0.0);
    };
    auto asStatic = renderer().render(context(), *gpu, none, frame);
    ASSERT_TRUE(asStatic.ok()) << asStatic.error().message;
    uint32_t compared = 0;
    double worst = 0.0;
    for (uint32_t y = 0; y < frame.height; ++y) {
      for (uint32_t x = 0; x < frame.width; ++x) {
        const float* sky = asStatic->image.at(x, y);
        if (sky[0] + sky[1] + sky[2] == 0.0f) continue;  // the black sky, not a sphere
        const float* want = asBaked->image.at(x, y);
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(double(sky[c]) - want[c]) / std::max(1e-3, double(want[c])));
        ++compared;
      }
    }
    EXPECT_GT(compared, 600u);
    EXPECT_LT(worst, limit) << shown->desc().name << " over " << compared << " sphere pixels";
    std::printf("%s: %u sphere pixels, worst relative difference %.2e\n", shown->desc().name.c_str(),
                compared, worst);
  }
}

TEST(BakedProbeFiles, AMissingOrMisshapenFileIsAnErrorNamingIt) {
  const std::filesystem::path folder = std::filesystem::path(testing::TempDir()) / "baked_probe_files";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::vector<CubeRgba32f> chain = {test::uniformCube(4, glm::vec3(1.0f)), test::uniformCube(2, glm::vec3(1.0f)),
                                          test::uniformCube(1, glm::vec3(1.0f))};
  ASSERT_TRUE(writeKtx2Cube(folder / "specular.ktx2", chain).ok());
  auto missing = ibl::loadBakedProbe(folder);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("irradiance.ktx2"), std::string::npos) << missing.error().message;
  ASSERT_TRUE(writeKtx2Cube(folder / "irradiance.ktx2", chain).ok());  // a chain where one cube belongs
  auto misshapen = ibl::loadBakedProbe(folder);
  ASSERT_FALSE(misshapen.ok());
  EXPECT_NE(misshapen.error().message.find("irradiance.ktx2: 3 levels; expected the irradiance cube alone"),
            std::string::npos)
      << misshapen.error().message;
  ASSERT_TRUE(writeKtx2Cube(folder / "irradiance.ktx2", {chain[0]}).ok());
  EXPECT_TRUE(ibl::loadBakedProbe(folder).ok());
}

TEST_F(ProbeSetTest, BadDescriptionsAndProbesAreNamedErrors) {
  ibl::ProbeSetDesc desc = testSet("bad");
  desc.size = 48;
  auto notPowerOfTwo = ProbeSet::create(context(), desc);
  ASSERT_FALSE(notPowerOfTwo.ok());
  EXPECT_NE(notPowerOfTwo.error().message.find("probe set \"bad\": size 48"), std::string::npos)
      << notPowerOfTwo.error().message;
  auto set = ProbeSet::create(context(), testSet("bad"));
  ASSERT_TRUE(set.ok());
  ibl::ProbeDesc inverted = roomProbe(ibl::ProbeUpdate::Once);
  inverted.influence.boxMin.x = 4.0f;
  auto refused = set->addProbe(inverted);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("probe 0: its influence box"), std::string::npos) << refused.error().message;
  ASSERT_TRUE(set->addProbe(roomProbe(ibl::ProbeUpdate::Once)).ok());
  ASSERT_TRUE(set->addProbe(roomProbe(ibl::ProbeUpdate::Once)).ok());
  auto full = set->addProbe(roomProbe(ibl::ProbeUpdate::Once));
  ASSERT_FALSE(full.ok());
  EXPECT_NE(full.error().message.find("the set is full (capacity 2)"), std::string::npos) << full.error().message;
}

}  // namespace
}  // namespace prism
