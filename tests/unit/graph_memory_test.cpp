// Transient memory: disjoint lifetimes share memory, overlapping ones never do.
#include <gtest/gtest.h>

#include "mock_graph_device.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

struct Handles {
  Texture texture;
};
constexpr auto kNoExecute = [](const Handles&, PassContext&) {};

bool overlap(const ResourcePlan& a, const ResourcePlan& b) {
  return a.heap == b.heap && a.offset < b.offset + b.size && b.offset < a.offset + a.size;
}

// step i reads what step i-1 wrote and writes a new texture: t0 -> t1 -> ... -> tn.
std::vector<Texture> chain(FrameGraph& graph, uint32_t length, const TextureDesc& desc) {
  std::vector<Texture> textures;
  for (uint32_t i = 0; i < length; ++i) {
    textures.push_back(graph
                           .addPass<Handles>(
                               "step" + std::to_string(i),
                               [&](Builder& b, Handles& h) {
                                 if (i > 0) (void)b.read(textures.back(), Access::SampledCompute);
                                 h.texture = b.create("t" + std::to_string(i), desc);
                                 h.texture = b.write(h.texture, Access::StorageWriteCompute);
                               },
                               kNoExecute)
                           .texture);
  }
  graph.addPass<Handles>(
      "present",
      [&](Builder& b, Handles&) {
        (void)b.read(textures.back(), Access::SampledFragment);
        b.sideEffect();
      },
      kNoExecute);
  return textures;
}

TEST(GraphMemory, DisjointLifetimesShareOverlappingNever) {
  FrameGraph graph;
  test::MockGraphDevice device;
  const auto desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 64, 64);
  const std::vector<Texture> textures = chain(graph, 6, desc);
  ASSERT_TRUE(graph.compile(device).ok());
  const CompiledGraph& plan = graph.compiled();
  for (size_t i = 0; i < textures.size(); ++i) {
    const ResourcePlan& a = plan.resources[graph.resourceOf(textures[i])];
    for (size_t j = i + 1; j < textures.size(); ++j) {
      const ResourcePlan& b = plan.resources[graph.resourceOf(textures[j])];
      const bool lifetimesOverlap = a.firstPass <= b.lastPass && b.firstPass <= a.lastPass;
      if (lifetimesOverlap) {
        EXPECT_FALSE(overlap(a, b)) << "t" << i << " and t" << j << " are alive together";
      }
    }
  }
  // t0 lives in steps 0-1 and t2 in steps 2-3: they reuse the same bytes.
  EXPECT_TRUE(
      overlap(plan.resources[graph.resourceOf(textures[0])], plan.resources[graph.resourceOf(textures[2])]));
  const VkDeviceSize one = device.imageRequirements(desc, 0).size;
  EXPECT_EQ(plan.unaliasedTransientBytes, 6 * one);
  EXPECT_EQ(plan.peakTransientBytes, 2 * one) << "a chain needs two textures' worth at any time";
}

TEST(GraphMemory, AliasedFirstUseWaitsForThePreviousOccupant) {
  FrameGraph graph;
  test::MockGraphDevice device;
  const std::vector<Texture> textures =
      chain(graph, 3, TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 32, 32));
  ASSERT_TRUE(graph.compile(device).ok());
  const CompiledGraph& plan = graph.compiled();
  const uint32_t t2 = graph.resourceOf(textures[2]);
  ASSERT_TRUE(overlap(plan.resources[graph.resourceOf(textures[0])], plan.resources[t2]));
  const PassPlan& step2 = plan.passes[2];
  bool found = false;
  for (uint32_t i = 0; i < step2.imageBarriers.count; ++i) {
    const ImageBarrierPlan& barrier = plan.imageBarriers[step2.imageBarriers.first + i];
    if (barrier.resource != t2) continue;
    found = true;
    EXPECT_EQ(barrier.oldLayout, VK_IMAGE_LAYOUT_UNDEFINED) << "aliased memory: content discarded";
    // t0 was written and sampled in compute: that use must finish first.
    EXPECT_EQ(barrier.srcStage, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(barrier.srcAccess, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  }
  EXPECT_TRUE(found);
}

TEST(GraphMemory, ImagesAndBuffersNeverShareAHeap) {
  FrameGraph graph;
  test::MockGraphDevice device;
  struct Both {
    Texture texture;
    Buffer buffer;
  };
  graph.addPass<Both>(
      "both",
      [](Builder& b, Both& d) {
        d.texture = b.write(b.create("image", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 8)),
                            Access::StorageWriteCompute);
        d.buffer = b.write(b.create("buffer", BufferDesc{4096}), Access::StorageBufferWriteCompute);
        b.sideEffect();
      },
      [](const Both&, PassContext&) {});
  ASSERT_TRUE(graph.compile(device).ok());
  const CompiledGraph& plan = graph.compiled();
  ASSERT_EQ(plan.heaps.size(), 2u);
  EXPECT_NE(plan.heaps[0].images, plan.heaps[1].images);
}

}  // namespace
}  // namespace prism::graph
