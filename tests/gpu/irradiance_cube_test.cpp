// The irradiance cube against the CPU cosine integral over the full-resolution source:
// a smooth sky, a sky with a small very bright sun, and the white furnace.
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/packing.hpp>

#include "gpu_fixture.hpp"
#include "math/cube_map.hpp"
#include "math/sh9.hpp"
#include "passes/irradiance_cube.hpp"
#include "passes/mipgen.hpp"
#include "prism/graph/graph_resources.hpp"
#include "test_cubes.hpp"
#include "vk/texture_io.hpp"

namespace prism {
namespace {

using graph::TextureDesc;

class IrradianceCubeTest : public test::GpuTest {
 protected:
  // Convolves `source` on the GPU into an irradiance cube of `size`; checks it against the
  // CPU integral within `tolerance` (relative).
  void expectMatchesReference(const CubeRgba32f& source, uint32_t size, double tolerance) {
    auto mips = passes::MipChain::create(state());
    auto convolve = passes::IrradianceCube::create(state());
    ASSERT_TRUE(mips.ok() && convolve.ok());
    const uint32_t mipLevels = TextureDesc::fullMipCount(source.size);
    const TextureDesc sourceDesc = TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, source.size, mipLevels);
    const TextureDesc outputDesc = TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, size);
    auto sourceImage = vk::createRgba16fTexture(state(), sourceDesc, source.faces, "test.irradiance_source");
    auto outputImage = vk::createRgba16fTexture(state(), outputDesc, {}, "test.irradiance");
    ASSERT_TRUE(sourceImage.ok() && outputImage.ok());
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    const graph::Texture chain =
        mips->add(graph, graph.importTexture("source", vk::importRested(*sourceImage, sourceDesc)));
    convolve->add(graph, chain,
                  graph.importTexture("irradiance", vk::importRested(*outputImage, outputDesc)));
    const Status compiled = graph.compile(resources);
    ASSERT_TRUE(compiled.ok()) << compiled.error().message;
    Status executed;
    ASSERT_TRUE(vk::submitOneShot(state(), "test.irradiance", [&](VkCommandBuffer cmd) {
                  executed = graph.execute(resources, cmd);
                }).ok());
    ASSERT_TRUE(executed.ok()) << executed.error().message;

    double worst = 0.0;
    for (uint32_t face = 0; face < 6; ++face) {
      auto result = vk::readRgba16f(state(), *outputImage, 0, face);
      ASSERT_TRUE(result.ok());
      for (uint32_t y = 0; y < size; ++y) {
        for (uint32_t x = 0; x < size; ++x) {
          const glm::dvec3 n(math::cubeTexelDirection(math::CubeFace(face), x, y, size));
          const glm::dvec3 expected = math::cosineIrradiance(source, n);
          for (int c = 0; c < 3; ++c) {
            const double error = std::abs(result->at(x, y)[c] - expected[c]) / std::max(expected[c], 1e-3);
            worst = std::max(worst, error);
            ASSERT_LT(error, tolerance) << "face " << face << " texel " << x << "," << y << " channel " << c
                                        << ": " << result->at(x, y)[c] << " vs " << expected[c];
          }
        }
      }
    }
    std::cout << "[ prism    ] worst relative error " << worst << "\n";
  }
};

TEST_F(IrradianceCubeTest, WhiteFurnaceIsPi) {
  expectMatchesReference(test::cubeFromDirections(
                             32, [](const glm::vec3&) { return glm::vec3(1.0f); }, test::Precision::Half),
                         8, 0.001);
}

TEST_F(IrradianceCubeTest, SmoothSkyWithinOnePercent) {
  expectMatchesReference(test::cubeFromDirections(
                             64,
                             [](const glm::vec3& d) {
                               const float up = std::max(0.0f, d.y);
                               return glm::vec3(0.3f + 2.0f * up, 0.4f + 1.5f * up, 0.6f + up * up);
                             },
                             test::Precision::Half),
                         16, 0.01);
}

CubeRgba32f skyWithSun(uint32_t size, float sunRadius) {
  const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
  return test::cubeFromDirections(
      size,
      [&](const glm::vec3& d) {
        const float inSun = glm::dot(d, sun) > std::cos(sunRadius) ? 2000.0f : 0.0f;
        return glm::vec3(0.2f + inSun, 0.3f + 0.9f * inSun, 0.5f + 0.7f * inSun);
      },
      test::Precision::Half);
}

TEST_F(IrradianceCubeTest, SkyWithASmallBrightSunWithinOnePercent) {
  expectMatchesReference(skyWithSun(64, 0.06f), 16, 0.01);
}

// A 128 source is read in 4x4-texel tiles; the sun (a few texels wide) straddles tiles
// and, for some output texels, the horizon.
TEST_F(IrradianceCubeTest, TiledSourceWithASmallBrightSunWithinOnePercent) {
  expectMatchesReference(skyWithSun(128, 0.03f), 12, 0.01);
}

TEST(EnvironmentTiling, ReadsAMipOfAtMost128InAtMost32Tiles) {
  using passes::EnvironmentTiles;
  const EnvironmentTiles::Tiling big = EnvironmentTiles::tiling(1024, 11);
  EXPECT_EQ(big.mip, 3u);
  EXPECT_EQ(big.tileTexels, 4u);
  EXPECT_EQ(big.grid, 32u);
  const EnvironmentTiles::Tiling small = EnvironmentTiles::tiling(20, 5);
  EXPECT_EQ(small.mip, 0u);
  EXPECT_EQ(small.tileTexels, 1u);
  EXPECT_EQ(small.grid, 20u);
  const EnvironmentTiles::Tiling odd = EnvironmentTiles::tiling(100, 1);  // not a multiple of the grid
  EXPECT_EQ(odd.tileTexels, 4u);
  EXPECT_EQ(odd.grid, 25u);
}

}  // namespace
}  // namespace prism
