// The BRDF LUT pass against its CPU reference (same sample set), on lavapipe.
#include <glm/gtc/packing.hpp>

#include <cstring>

#include "gpu_fixture.hpp"
#include "math/ggx.hpp"
#include "passes/brdf_lut.hpp"
#include "prism/graph/graph_resources.hpp"
#include "vk/texture_io.hpp"

namespace prism {
namespace {

class BrdfLutTest : public test::GpuTest {};

TEST_F(BrdfLutTest, MatchesTheCpuIntegral) {
  constexpr uint32_t kSize = 32, kSamples = 256;
  auto pass = passes::BrdfLut::create(state());
  ASSERT_TRUE(pass.ok()) << pass.error().message;
  vk::ImageDesc desc;
  desc.format = passes::BrdfLut::kFormat;
  desc.extent = {kSize, kSize, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  auto image = vk::createImage(state(), desc, "test.brdf_lut");
  ASSERT_TRUE(image.ok());

  graph::GraphResources resources(context());
  graph::FrameGraph graph;
  graph::ImportedTexture imported;
  imported.image = image->get();
  imported.desc = graph::TextureDesc::image2D(desc.format, kSize, kSize);
  imported.usage = desc.usage;
  imported.hasExit = true;  // starts UNDEFINED, ends readable
  imported.exit = {vk::kSampledRest.layout, vk::kSampledRest.stage, vk::kSampledRest.access};
  pass->add(graph, graph.importTexture("lut", imported), kSamples);
  ASSERT_TRUE(graph.compile(resources).ok());
  Status executed;
  ASSERT_TRUE(vk::submitOneShot(state(), "test.brdf_lut", [&](VkCommandBuffer cmd) {
                executed = graph.execute(resources, cmd);
              }).ok());
  ASSERT_TRUE(executed.ok()) << executed.error().message;

  auto bytes = vk::readImage(state(), *image, 0, 0, vk::kSampledRest);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  std::vector<uint16_t> halves(kSize * kSize * 2);
  std::memcpy(halves.data(), bytes->data(), halves.size() * 2);
  float worst = 0.0f;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec2 expected =
          math::integrateSpecularBrdf((x + 0.5f) / kSize, (y + 0.5f) / kSize, kSamples);
      for (int c = 0; c < 2; ++c) {
        const float got = glm::unpackHalf1x16(halves[(y * kSize + x) * 2 + c]);
        worst = std::max(worst, std::abs(got - expected[c]));
        ASSERT_NEAR(got, expected[c], 2e-3f) << "texel " << x << "," << y << " channel " << c;
      }
    }
  }
  std::cout << "[ prism    ] worst |GPU - CPU| " << worst << "\n";
}

}  // namespace
}  // namespace prism
