// The irradiance cube against the CPU cosine integral over the full-resolution source:
// a smooth sky, a sky with a small very bright sun, and the white furnace.
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/packing.hpp>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "math/cube_map.hpp"
#include "passes/irradiance_cube.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/math/sh9.hpp"
#include "prism/passes/mipgen.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

using graph::TextureDesc;

class IrradianceCubeTest : public test::GpuTest {
 protected:
  // Convolves `source` on the GPU into an irradiance cube of `size`; checks it against the
  // CPU integral within `tolerance` (relative).
  void expectMatchesReference(const CubeRgba32f& source, uint32_t size, double tolerance) {
    auto mips = passes::MipChain::create(context());
    auto convolve = passes::IrradianceCube::create(state());
    auto tileTree = passes::EnvironmentTiles::create(state());
    ASSERT_TRUE(mips.ok() && convolve.ok() && tileTree.ok());
    const uint32_t mipLevels = TextureDesc::fullMipCount(source.size);
    const TextureDesc sourceDesc = TextureDesc::cube(graph::kRadianceFormat, source.size, mipLevels);
    const TextureDesc outputDesc = TextureDesc::cube(graph::kRadianceFormat, size);
    auto sourceImage =
        graph::createFloatTexture(state(), sourceDesc, source.faces, "test.irradiance_source");
    auto outputImage = graph::createFloatTexture(state(), outputDesc, {}, "test.irradiance");
    ASSERT_TRUE(sourceImage.ok() && outputImage.ok());
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    const graph::Texture chain =
        mips->add(graph, graph.importTexture("source", graph::importRested(*sourceImage, sourceDesc)));
    passes::RadianceStore store =
        passes::addRadianceStore(state(), graph, "test", ibl::CubeStorage::float32());
    convolve->add(graph, chain, tileTree->add(graph, chain, "test"),
                  graph.importTexture("irradiance", graph::importRested(*outputImage, outputDesc)), store);
    const Status compiled = graph.compile(resources);
    ASSERT_TRUE(compiled.ok()) << compiled.error().message;
    const Status executed = graph::executeOneShot(state(), graph, resources, "test.irradiance");
    ASSERT_TRUE(executed.ok()) << executed.error().message;

    double worst = 0.0;
    for (uint32_t face = 0; face < 6; ++face) {
      auto result = graph::readFloatTexture(state(), *outputImage, 0, face);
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
                         8, 4e-4);  // measured 1.8e-4
}

// Bounds: 2x the worst error this code measures (printed), not round numbers.
TEST_F(IrradianceCubeTest, SmoothSkyWithinItsMeasuredError) {
  expectMatchesReference(test::cubeFromDirections(
                             64,
                             [](const glm::vec3& d) {
                               const float up = std::max(0.0f, d.y);
                               return glm::vec3(0.3f + 2.0f * up, 0.4f + 1.5f * up, 0.6f + up * up);
                             },
                             test::Precision::Half),
                         16, 0.003);  // measured 0.15%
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

TEST_F(IrradianceCubeTest, SkyWithASmallBrightSunWithinItsMeasuredError) {
  expectMatchesReference(skyWithSun(64, 0.06f), 16, 2e-4);  // measured 6.7e-5 (3x: one ulp-scale)
}

// A 128 source: the sun (a few texels wide) straddles tiles
// and, for some output texels, the horizon.
TEST_F(IrradianceCubeTest, TiledSourceWithASmallBrightSunWithinItsMeasuredError) {
  expectMatchesReference(skyWithSun(128, 0.03f), 12, 3e-4);  // measured 1.5e-4
}

TEST(EnvironmentTileTree, QuadtreeOverAMipOfAtMost256UpToFourRootsAFaceSide) {
  using passes::EnvironmentTiles;
  const EnvironmentTiles::Tree big = EnvironmentTiles::tree(1024, 11);
  EXPECT_EQ(big.mip, 2u);
  EXPECT_EQ(big.size, 256u);
  EXPECT_EQ(big.levels, 6u);  // 128, 64, 32, 16, 8, 4 tiles a face side
  EXPECT_EQ(big.grid(1), 128u);
  EXPECT_EQ(big.grid(6), 4u);
  EXPECT_EQ(big.tileCount(), 6u * (128 * 128 + 64 * 64 + 32 * 32 + 16 * 16 + 8 * 8 + 4 * 4));
  const EnvironmentTiles::Tree odd = EnvironmentTiles::tree(100, 1);  // no mips, not a power of 2
  EXPECT_EQ(odd.mip, 0u);
  EXPECT_EQ(odd.levels, 5u);  // 50, 25, 13, 7, 4
  EXPECT_EQ(odd.grid(4), 7u);
  const EnvironmentTiles::Tree tiny = EnvironmentTiles::tree(3, 2);
  EXPECT_EQ(tiny.levels, 1u);
  EXPECT_EQ(tiny.grid(1), 2u);
  // A 2^k-texel tile of a 256 face is about 1.41 * 2^k / 256 radians from centre to corner.
  EXPECT_EQ(big.levelWithRadius(0.0f), 1u);
  EXPECT_EQ(big.levelWithRadius(0.1f), 4u);  // 16 texels: 0.088
  EXPECT_EQ(big.levelWithRadius(10.0f), 6u);
}

}  // namespace
}  // namespace prism
