// Probe blending weights (math/probe_blend.hpp): one box, the overlap of two against the
// documented formula, outside every box, and the four-probe limit by priority.
#include <gtest/gtest.h>

#include <vector>

#include "prism/math/probe_blend.hpp"

namespace prism::math {
namespace {

const ProbeInfluence kLeft{{-2, -1, -1}, {0.5f, 1, 1}, 0.5f, 0.0f};
const ProbeInfluence kRight{{-0.5f, -1, -1}, {2, 1, 1}, 1.0f, 0.0f};

TEST(ProbeBlend, APointDeepInsideOneBoxReadsThatProbeOnly) {
  const std::vector<ProbeInfluence> probes{kLeft, kRight};
  const ProbeBlend blend = blendProbes(probes, {-1.2f, 0, 0});
  ASSERT_EQ(blend.count, 1u);
  EXPECT_EQ(blend.probe[0], 0u);
  EXPECT_FLOAT_EQ(blend.weight[0], 1.0f);
  EXPECT_FLOAT_EQ(blend.environment, 0.0f);
}

TEST(ProbeBlend, NearABoxFaceTheEnvironmentTakesTheRest) {
  const std::vector<ProbeInfluence> probes{kLeft};
  // 0.2 from the box's y face with a blend distance of 0.5.
  const ProbeBlend blend = blendProbes(probes, {-1.0f, 0.8f, 0});
  ASSERT_EQ(blend.count, 1u);
  EXPECT_NEAR(blend.weight[0], 0.2f / 0.5f, 1e-6f);
  EXPECT_NEAR(blend.environment, 1.0f - 0.4f, 1e-6f);
}

TEST(ProbeBlend, TheOverlapOfTwoReadsTheDocumentedWeights) {
  const std::vector<ProbeInfluence> probes{kLeft, kRight};
  // x = 0.2: 0.3 inside the left box's +x face (blend 0.5), 0.7 inside the right box's
  // -x face (blend 1): weights 0.6 and 0.7 sum to 1.3, normalised.
  const ProbeBlend blend = blendProbes(probes, {0.2f, 0, 0});
  ASSERT_EQ(blend.count, 2u);
  EXPECT_EQ(blend.probe[0], 1u) << "equal priority: the larger weight first";
  EXPECT_NEAR(blend.weight[0], 0.7f / 1.3f, 1e-6f);
  EXPECT_NEAR(blend.weight[1], 0.6f / 1.3f, 1e-6f);
  EXPECT_FLOAT_EQ(blend.environment, 0.0f);
  // Near the top face too (0.1 inside y): 0.2 and 0.1, the environment takes 0.7.
  const ProbeBlend edge = blendProbes(probes, {0.2f, 0.9f, 0});
  ASSERT_EQ(edge.count, 2u);
  EXPECT_NEAR(edge.weight[0] + edge.weight[1], 0.3f, 1e-6f);
  EXPECT_NEAR(edge.environment, 0.7f, 1e-6f);
}

TEST(ProbeBlend, OutsideEveryBoxReadsTheGlobalEnvironment) {
  const std::vector<ProbeInfluence> probes{kLeft, kRight};
  const ProbeBlend blend = blendProbes(probes, {0, 3, 0});
  EXPECT_EQ(blend.count, 0u);
  EXPECT_FLOAT_EQ(blend.environment, 1.0f);
}

TEST(ProbeBlend, AtMostFourProbesHigherPriorityFirst) {
  std::vector<ProbeInfluence> probes;
  for (int i = 0; i < 6; ++i) probes.push_back({{-1, -1, -1}, {1, 1, 1}, 0.0f, float(i % 3)});
  const ProbeBlend blend = blendProbes(probes, {0, 0, 0});
  ASSERT_EQ(blend.count, 4u);
  EXPECT_EQ(blend.probe[0], 2u);
  EXPECT_EQ(blend.probe[1], 5u);
  EXPECT_EQ(blend.probe[2], 1u);
  EXPECT_EQ(blend.probe[3], 4u);
  for (uint32_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(blend.weight[i], 0.25f);
}

}  // namespace
}  // namespace prism::math
