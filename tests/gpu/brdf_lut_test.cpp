// The BRDF LUT pass against its CPU reference (same sample set), on lavapipe.
#include <glm/gtc/packing.hpp>

#include <cstring>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "math/ggx.hpp"
#include "passes/brdf_lut.hpp"
#include "prism/graph/graph_resources.hpp"

namespace prism {
namespace {

class BrdfLutTest : public test::GpuTest {
 protected:
  struct Baked {
    std::vector<glm::vec2> lut;        // (A, B), row by row
    std::vector<float> averageAlbedo;  // per row
  };

  // Runs the pass on a size x size LUT and reads both outputs back.
  Baked bake(uint32_t size, uint32_t samples) {
    auto pass = passes::BrdfLut::create(state());
    EXPECT_TRUE(pass.ok()) << pass.error().message;
    vk::ImageDesc desc;
    desc.format = passes::BrdfLut::kFormat;
    desc.extent = {size, size, 1};
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    auto image = vk::createImage(state(), desc, "test.brdf_lut");
    vk::ImageDesc albedoDesc = desc;
    albedoDesc.format = passes::BrdfLut::kAverageFormat;
    albedoDesc.extent = {size, 1, 1};
    auto albedo = vk::createImage(state(), albedoDesc, "test.brdf_lut.average_albedo");
    EXPECT_TRUE(image.ok() && albedo.ok());

    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    graph::ImportedTexture imported;
    imported.image = image->get();
    imported.desc = graph::TextureDesc::image2D(desc.format, size, size);
    imported.usage = desc.usage;
    imported.hasExit = true;  // starts UNDEFINED, ends readable
    imported.exit = {graph::kSampledRest.layout, graph::kSampledRest.stage, graph::kSampledRest.access};
    graph::ImportedTexture importedAlbedo = imported;
    importedAlbedo.image = albedo->get();
    importedAlbedo.desc = graph::TextureDesc::image2D(albedoDesc.format, size, 1);
    pass->add(graph, graph.importTexture("lut", imported), graph.importTexture("albedo", importedAlbedo),
              samples);
    EXPECT_TRUE(graph.compile(resources).ok());
    const Status executed = graph::executeOneShot(state(), graph, resources, "test.brdf_lut");
    EXPECT_TRUE(executed.ok()) << executed.error().message;

    Baked baked;
    auto bytes = vk::readImage(state(), *image, 0, 0, graph::kSampledRest);
    auto albedoBytes = vk::readImage(state(), *albedo, 0, 0, graph::kSampledRest);
    EXPECT_TRUE(bytes.ok() && albedoBytes.ok());
    if (!bytes.ok() || !albedoBytes.ok()) return baked;
    std::vector<uint16_t> halves(size * size * 2);
    std::memcpy(halves.data(), bytes->data(), halves.size() * 2);
    for (size_t i = 0; i < halves.size(); i += 2) {
      baked.lut.emplace_back(glm::unpackHalf1x16(halves[i]), glm::unpackHalf1x16(halves[i + 1]));
    }
    baked.averageAlbedo.resize(size);
    std::memcpy(baked.averageAlbedo.data(), albedoBytes->data(), size * sizeof(float));
    return baked;
  }
};

TEST_F(BrdfLutTest, MatchesTheCpuIntegral) {
  constexpr uint32_t kSize = 32, kSamples = 256;
  const Baked baked = bake(kSize, kSamples);
  ASSERT_EQ(baked.lut.size(), kSize * kSize);
  float worst = 0.0f, worstAverage = 0.0f;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec2 expected =
          math::integrateSpecularBrdf((x + 0.5f) / kSize, (y + 0.5f) / kSize, kSamples);
      for (int c = 0; c < 2; ++c) {
        const float got = baked.lut[y * kSize + x][c];
        worst = std::max(worst, std::abs(got - expected[c]));
        ASSERT_NEAR(got, expected[c], 2e-3f) << "texel " << x << "," << y << " channel " << c;
      }
    }
    const float expected = math::averageSpecularAlbedo((y + 0.5f) / kSize, kSize, kSamples);
    worstAverage = std::max(worstAverage, std::abs(baked.averageAlbedo[y] - expected));
    ASSERT_NEAR(baked.averageAlbedo[y], expected, 1e-4f) << "row " << y;
  }
  std::cout << "[ prism    ] worst |GPU - CPU| " << worst << ", average albedo " << worstAverage << "\n";
}

// Kulla-Conty: with F0 = 1, single scattering E(mu) = A + B plus the multi-scatter lobe
// f_ms = (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg)) integrates to 1 for every mu_o and
// roughness (a white furnace); the test integrates f_ms over the LUT's own rows (midpoint
// in mu). Smooth rows lose almost nothing (E_avg ~ 1), rough ones lose a lot.
TEST_F(BrdfLutTest, MultiScatterTermMakesAWhiteFurnace) {
  constexpr uint32_t kSize = 64;
  const Baked baked = bake(kSize, passes::BrdfLut::kDefaultSamples);
  ASSERT_EQ(baked.lut.size(), kSize * kSize);
  const auto albedo = [&](uint32_t x, uint32_t y) {
    return baked.lut[y * kSize + x].x + baked.lut[y * kSize + x].y;
  };
  float worst = 0.0f;
  for (uint32_t y = 0; y < kSize; ++y) {
    const float average = baked.averageAlbedo[y];
    ASSERT_GT(average, 0.0f);
    ASSERT_LE(average, 1.0f + 1e-3f);
    // Below 1% of lost energy, the LUT's half-float rounding (5e-4) is a sizeable part of
    // 1 - E and the check would measure rounding; there is little to compensate there.
    if (average > 0.99f) continue;
    // Integral over the hemisphere of (1 - E(mu_i)) mu_i = 2 pi integral of (1 - E) mu dmu.
    double missing = 0.0;
    for (uint32_t x = 0; x < kSize; ++x) missing += (1.0 - albedo(x, y)) * ((x + 0.5) / kSize);
    missing *= 2.0 * std::acos(-1.0) / kSize;
    for (uint32_t x = 0; x < kSize; ++x) {
      const double multiScatter = (1.0 - albedo(x, y)) * missing / (std::acos(-1.0) * (1.0 - average));
      const double total = albedo(x, y) + multiScatter;
      worst = std::max(worst, float(std::abs(total - 1.0)));
      ASSERT_NEAR(total, 1.0, 5e-3) << "mu " << (x + 0.5) / kSize << " row " << y;
    }
  }
  EXPECT_GT(baked.averageAlbedo[0], 0.99f);         // roughness 0.008: a mirror keeps its energy
  EXPECT_LT(baked.averageAlbedo[kSize - 1], 0.8f);  // roughness ~1 loses a fifth or more
  std::cout << "[ prism    ] worst |E + E_ms - 1| " << worst << "; E_avg " << baked.averageAlbedo[0]
            << " (smooth) to " << baked.averageAlbedo[kSize - 1] << " (rough)\n";
}

}  // namespace
}  // namespace prism
