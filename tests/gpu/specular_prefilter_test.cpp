// The GGX specular chain against a brute-force CPU integral over every source texel,
// and the white furnace (every level of a constant environment is that constant).
#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

#include <random>

#include "gpu_fixture.hpp"
#include "math/cube_map.hpp"
#include "math/ggx.hpp"
#include "passes/mipgen.hpp"
#include "passes/specular_prefilter.hpp"
#include "prism/graph/graph_resources.hpp"
#include "test_cubes.hpp"
#include "vk/texture_io.hpp"

namespace prism {
namespace {

using graph::TextureDesc;

// Brute force: the GGX-lobe-weighted mean of L(l) n.l over every source texel (N = V).
glm::dvec3 referencePrefilter(const CubeRgba32f& source, const glm::dvec3& n, float roughness) {
  const float alpha = std::max(roughness * roughness, 1e-4f);
  glm::dvec3 sum(0.0);
  double weight = 0.0;
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < source.size; ++y) {
      for (uint32_t x = 0; x < source.size; ++x) {
        const glm::dvec3 l(math::cubeTexelDirection(math::CubeFace(face), x, y, source.size));
        const double nol = glm::dot(n, l);
        if (nol <= 0.0) continue;
        const glm::dvec3 h = glm::normalize(n + l);
        const double w = math::ggxDistribution(float(glm::dot(n, h)), alpha) * nol *
                         math::cubeTexelSolidAngle(x, y, source.size);
        const float* texel = source.faces[face].at(x, y);
        sum += glm::dvec3(texel[0], texel[1], texel[2]) * w;
        weight += w;
      }
    }
  }
  return sum / weight;
}

class SpecularPrefilterTest : public test::GpuTest {
 protected:
  // Prefilters `source` into a chain of the same size; returns the chain image.
  vk::Image prefilter(const CubeRgba32f& source, uint32_t levels, uint32_t samples, bool filtered = true) {
    auto mips = passes::MipChain::create(state());
    auto specular = passes::SpecularPrefilter::create(state());
    EXPECT_TRUE(mips.ok() && specular.ok());
    const uint32_t full = TextureDesc::fullMipCount(source.size);
    const TextureDesc environmentDesc = TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, source.size, full);
    const TextureDesc chainDesc = TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, source.size, levels);
    auto environment = vk::createRgba16fTexture(state(), environmentDesc, source.faces, "test.environment");
    auto chain = vk::createRgba16fTexture(state(), chainDesc, {}, "test.specular");
    EXPECT_TRUE(environment.ok() && chain.ok());
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    const graph::Texture env =
        mips->add(graph, graph.importTexture("environment", vk::importRested(*environment, environmentDesc)));
    specular->add(graph, env, graph.importTexture("specular", vk::importRested(*chain, chainDesc)), samples,
                  filtered);
    const Status compiled = graph.compile(resources);
    EXPECT_TRUE(compiled.ok()) << compiled.error().message;
    Status executed;
    EXPECT_TRUE(vk::submitOneShot(state(), "test.specular", [&](VkCommandBuffer cmd) {
                  executed = graph.execute(resources, cmd);
                }).ok());
    EXPECT_TRUE(executed.ok()) << executed.error().message;
    return std::move(chain).value();
  }
};

TEST_F(SpecularPrefilterTest, WhiteFurnaceAtEveryLevel) {
  const CubeRgba32f source = test::cubeFromDirections(
      32, [](const glm::vec3&) { return glm::vec3(1.0f); }, test::Precision::Half);
  const vk::Image chain = prefilter(source, 6, passes::SpecularPrefilter::kDefaultSamples);
  for (uint32_t level = 0; level < 6; ++level) {
    for (uint32_t face = 0; face < 6; ++face) {
      auto texels = vk::readRgba16f(state(), chain, level, face);
      ASSERT_TRUE(texels.ok());
      for (size_t i = 0; i < texels->pixels.size(); i += 4) {
        ASSERT_NEAR(texels->pixels[i], 1.0f, 0.005f) << "level " << level << " face " << face;
      }
    }
  }
}

CubeRgba32f skyWithSun() {
  const glm::vec3 sun = glm::normalize(glm::vec3(-0.4f, 0.7f, 0.5f));
  return test::cubeFromDirections(
      32,
      [&](const glm::vec3& d) {
        const float up = std::max(0.0f, d.y);
        const float glow = std::pow(std::max(0.0f, glm::dot(d, sun)), 64.0f) * 50.0f;
        return glm::vec3(0.2f + 1.5f * up + glow, 0.3f + up + 0.9f * glow, 0.5f + 0.8f * up + 0.7f * glow);
      },
      test::Precision::Half);
}

// RMS relative error of levels 1.. of `chain` against the brute force at 200 random
// texels per level; each must stay under `limit`.
void expectLevelsMatch(Context::State& state, const CubeRgba32f& source, const vk::Image& chain,
                       uint32_t kLevels, double limit) {
  std::mt19937 random(5);
  for (uint32_t level = 1; level < kLevels; ++level) {
    const uint32_t size = 32 >> level;
    std::array<ImageRgba32f, 6> faces;
    for (uint32_t face = 0; face < 6; ++face) {
      auto texels = vk::readRgba16f(state, chain, level, face);
      ASSERT_TRUE(texels.ok());
      faces[face] = std::move(texels).value();
    }
    double squared = 0.0;
    constexpr int kProbes = 200;
    for (int probe = 0; probe < kProbes; ++probe) {
      const uint32_t face = random() % 6, x = random() % size, y = random() % size;
      const glm::dvec3 n(math::cubeTexelDirection(math::CubeFace(face), x, y, size));
      const glm::dvec3 expected = referencePrefilter(source, n, math::roughnessForMip(level, kLevels));
      const float* got = faces[face].at(x, y);
      for (int c = 0; c < 3; ++c) {
        const double relative = (got[c] - expected[c]) / expected[c];
        squared += relative * relative / 3.0;
      }
    }
    const double rms = std::sqrt(squared / kProbes);
    std::cout << "[ prism    ] level " << level << " (roughness " << math::roughnessForMip(level, kLevels)
              << "): RMS relative error " << rms * 100.0 << "%\n";
    EXPECT_LT(rms, limit) << "level " << level;
  }
}

TEST_F(SpecularPrefilterTest, FilteredImportanceSamplingMatchesTheBruteForceIntegral) {
  const CubeRgba32f source = skyWithSun();
  const vk::Image chain = prefilter(source, 6, passes::SpecularPrefilter::kDefaultSamples);
  expectLevelsMatch(state(), source, chain, 6, 0.02);
}

TEST_F(SpecularPrefilterTest, PlainImportanceSamplingConvergesToTheSameIntegral) {
  // Checks the estimator and the reference against each other: 1,024 samples, mip 0 only.
  const CubeRgba32f source = skyWithSun();
  const vk::Image chain = prefilter(source, 6, 1024, false);
  expectLevelsMatch(state(), source, chain, 6, 0.01);
}

}  // namespace
}  // namespace prism
