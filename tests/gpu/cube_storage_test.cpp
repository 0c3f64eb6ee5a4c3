// Runtime cubes of another precision (ibl/cube_storage.hpp) through ibl::ProbePasses: a
// half chain and irradiance cube hold radiance x their scale; what passes half's range
// is written as 65,504 and counted, never Inf; a target of another format than the
// storage's is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/ibl/probe_passes.hpp"
#include "prism/try.hpp"
#include "test_cubes.hpp"
#include "vk/resources.hpp"

namespace prism {
namespace {

using graph::TextureDesc;

constexpr uint32_t kSize = 32, kIrradiance = 8;

struct Baked {
  CubeRgba32f specularLevels[6];
  CubeRgba32f irradiance;
  uint32_t clamped = 0;
  uint32_t levels = 0;
};

class CubeStorageTest : public test::GpuTest {
 protected:
  // The probe of a constant environment of `radiance`, stored as `storage` says.
  Result<Baked> bake(float radiance, const ibl::CubeStorage& storage, VkFormat targetFormat) {
    PRISM_TRY_ASSIGN(const ibl::ProbePasses passes, ibl::ProbePasses::create(context()));
    const CubeRgba32f environment = test::uniformCube(kSize, glm::vec3(radiance));
    const TextureDesc environmentDesc =
        TextureDesc::cube(VK_FORMAT_R32G32B32A32_SFLOAT, kSize, TextureDesc::fullMipCount(kSize));
    const TextureDesc specularDesc = TextureDesc::cube(targetFormat, kSize, 6);
    const TextureDesc irradianceDesc = TextureDesc::cube(targetFormat, kIrradiance);
    PRISM_TRY_ASSIGN(
        vk::Image environmentImage,
        graph::createFloatTexture(state(), environmentDesc, environment.faces, "test.environment"));
    PRISM_TRY_ASSIGN(vk::Image specular,
                     graph::createFloatTexture(state(), specularDesc, {}, "test.specular"));
    PRISM_TRY_ASSIGN(vk::Image irradiance,
                     graph::createFloatTexture(state(), irradianceDesc, {}, "test.irradiance"));
    PRISM_TRY_ASSIGN(vk::Buffer clamped,
                     vk::createBuffer(state(),
                                      {ibl::ProbeTargets::kClampedBytes,
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUsage::Readback},
                                      "test.clamped"));
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    ibl::ProbeTargets targets;
    targets.specular = graph.importTexture("specular", graph::importRested(specular, specularDesc));
    targets.irradiance = graph.importTexture("irradiance", graph::importRested(irradiance, irradianceDesc));
    graph::ImportedBuffer count;
    count.buffer = clamped.get();
    count.desc = {ibl::ProbeTargets::kClampedBytes};
    count.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    count.hasExit = true;
    count.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    targets.clamped = graph.importBuffer("clamped", count);
    ibl::ProbeSettings settings;
    settings.storage = storage;
    settings.irradianceSize = kIrradiance;
    passes.add(graph,
               graph.importTexture("environment", graph::importRested(environmentImage, environmentDesc)),
               settings, targets);
    PRISM_TRY(graph.compile(resources));
    PRISM_TRY(graph::executeOneShot(state(), graph, resources, "test.cube_storage"));
    Baked baked;
    baked.levels = specularDesc.mipLevels;
    for (uint32_t level = 0; level < baked.levels; ++level) {
      PRISM_TRY_ASSIGN(baked.specularLevels[level], graph::readFloatCube(state(), specular, level));
    }
    PRISM_TRY_ASSIGN(baked.irradiance, graph::readFloatCube(state(), irradiance, 0));
    std::memcpy(&baked.clamped, clamped.mapped(), sizeof baked.clamped);
    return baked;
  }
};

// Calls `check` with every radiance channel of `cube`.
template <typename Check>
void forEachChannel(const CubeRgba32f& cube, Check check) {
  for (const ImageRgba32f& face : cube.faces)
    for (size_t i = 0; i < face.pixels.size(); ++i)
      if (i % 4 != 3) check(face.pixels[i]);
}

TEST_F(CubeStorageTest, AHalfProbeHoldsRadianceTimesItsScale) {
  const ibl::CubeStorage storage{VK_FORMAT_R16G16B16A16_SFLOAT, 0.25f};
  auto baked = bake(3.0f, storage, storage.format);
  ASSERT_TRUE(baked.ok()) << baked.error().message;
  for (uint32_t level = 0; level < baked->levels; ++level)
    forEachChannel(baked->specularLevels[level],
                   [&](float v) { ASSERT_NEAR(v, 0.75f, 0.75f * 2e-3f) << level; });
  const float irradiance = float(3.0 * std::numbers::pi * 0.25);
  forEachChannel(baked->irradiance, [&](float v) { ASSERT_NEAR(v, irradiance, irradiance * 3e-3f); });
  EXPECT_EQ(baked->clamped, 0u);
}

TEST_F(CubeStorageTest, RadiancePastHalfIsWrittenAsItsLargestValueAndCounted) {
  auto baked = bake(1.0e5f, {}, VK_FORMAT_R16G16B16A16_SFLOAT);
  ASSERT_TRUE(baked.ok()) << baked.error().message;
  uint32_t texels = 0;
  for (uint32_t level = 0; level < baked->levels; ++level) {
    forEachChannel(baked->specularLevels[level], [](float v) { ASSERT_EQ(v, ibl::CubeStorage::kHalfMax); });
    texels += 6 * (kSize >> level) * (kSize >> level);
  }
  forEachChannel(baked->irradiance, [](float v) { ASSERT_EQ(v, ibl::CubeStorage::kHalfMax); });
  texels += 6 * kIrradiance * kIrradiance;
  EXPECT_EQ(baked->clamped, texels) << "every texel of the chain and the irradiance cube";

  // Float32 holds it, counting none.
  auto full = bake(1.0e5f, ibl::CubeStorage::float32(), VK_FORMAT_R32G32B32A32_SFLOAT);
  ASSERT_TRUE(full.ok()) << full.error().message;
  forEachChannel(full->specularLevels[0], [](float v) { ASSERT_EQ(v, 1.0e5f); });
  EXPECT_EQ(full->clamped, 0u);
}

TEST_F(CubeStorageTest, ATargetOfAnotherFormatThanTheStorageIsRefusedByName) {
  auto baked = bake(1.0f, {}, VK_FORMAT_R32G32B32A32_SFLOAT);
  ASSERT_FALSE(baked.ok());
  EXPECT_NE(
      baked.error().message.find(
          "the irradiance target is R32G32B32A32_SFLOAT, ProbeSettings::storage is R16G16B16A16_SFLOAT"),
      std::string::npos)
      << baked.error().message;
}

}  // namespace
}  // namespace prism
