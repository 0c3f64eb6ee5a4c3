// Issue 30: a host's untextured material once had to fill 12 texture slots with white
// texels of its own (about 40 lines of Vulkan). Empty slots now take Prism's defaults:
// drawing with no MaterialTextures at all gives the same picture as the scene's own white
// textures, validation clean.
#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/ibl/probe_passes.hpp"
#include "prism/passes/forward.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/try.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class DefaultTexturesTest : public test::GpuTest {};

TEST_F(DefaultTexturesTest, AMaterialWithNoTextureSlotsDrawsAsWithWhiteTextures) {
  scene::Scene scene;
  scene::Material gold;
  gold.baseColor = {1.0f, 0.8f, 0.4f, 1.0f};
  gold.metallic = 0.7f;
  gold.roughness = 0.4f;
  scene::Material classic;
  classic.model = scene::ShadingModel::Classic;
  scene.materials = {gold, classic};
  scene::MeshBuilder builder(scene);
  builder.sphere({-0.5f, 0, 0}, 0.45f, 16, 32, 0);
  builder.sphere({0.5f, 0, 0}, 0.45f, 16, 32, 1);
  builder.finish("spheres");
  auto gpu = scene::GpuScene::upload(context(), scene);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  auto probe = ibl::ProbePasses::create(context());
  auto forward = passes::ForwardPass::create(context());
  ASSERT_TRUE(probe.ok() && forward.ok());

  constexpr uint32_t kSize = 48;
  const CubeRgba32f sky = test::cubeFromDirections(16, [](const glm::vec3& d) { return 0.6f + 0.4f * d; });
  const graph::TextureDesc skyDesc =
      graph::TextureDesc::cube(graph::kRadianceFormat, 16, graph::TextureDesc::fullMipCount(16));
  auto skyImage = graph::createFloatTexture(state(), skyDesc, sky.faces, "test.sky");
  ASSERT_TRUE(skyImage.ok());
  const auto draw = [&](const SceneView& view) -> Result<ImageRgba32f> {
    const graph::TextureDesc colorDesc = graph::TextureDesc::image2D(graph::kRadianceFormat, kSize, kSize);
    PRISM_TRY_ASSIGN(vk::Image color, graph::createFloatTexture(state(), colorDesc, {}, "test.color"));
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    const ibl::ProbeResults lit = probe->add(
        graph, graph.importTexture("sky", graph::importRested(*skyImage, skyDesc)), ibl::ProbeSettings::offline());
    passes::ForwardSettings settings;
    settings.camera = math::lookAtCamera({0, 0.2f, 2.5f}, glm::vec3(0.0f), 0.8f, 1.0f, 0.1f, 20.0f);
    const passes::ForwardPass::Targets drawn =
        forward->add(graph, view, lit.lighting, settings, graph.importTexture("color", graph::importRested(color, colorDesc)),
                     graph.create("depth", graph::TextureDesc::image2D(passes::ForwardPass::kDepthFormat, kSize, kSize)));
    (void)drawn;
    PRISM_TRY(graph.compile(resources));
    PRISM_TRY(graph::executeOneShot(state(), graph, resources, "test.defaults"));
    return graph::readFloatTexture(state(), color, 0, 0);
  };
  auto textured = draw(gpu->view());
  ASSERT_TRUE(textured.ok()) << textured.error().message;
  SceneView bare = gpu->view();
  bare.materialTextures = {};  // no slots at all
  bare.images = {};
  for (int frame = 0; frame < 2; ++frame) {  // the first frame clears the defaults, the second reuses them
    auto untextured = draw(bare);
    ASSERT_TRUE(untextured.ok()) << untextured.error().message;
    uint32_t lit = 0;
    for (size_t i = 0; i < textured->pixels.size(); ++i) {
      ASSERT_NEAR(untextured->pixels[i], textured->pixels[i], 1e-6f) << "value " << i << ", frame " << frame;
      lit += textured->pixels[i] > 0.05f;
    }
    EXPECT_GT(lit, 1000u) << "the spheres were drawn";
  }
}

}  // namespace
}  // namespace prism
