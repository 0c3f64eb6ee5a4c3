// The barrier plan, checked exactly, without a GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <tuple>

#include "mock_graph_device.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

struct Handles {
  Texture texture;
};
constexpr auto kNoExecute = [](const Handles&, PassContext&) {};

constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kColorOutput = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkAccessFlags2 kStorageWrite = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
constexpr VkAccessFlags2 kColorWrite = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kColorReadWrite = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | kColorWrite;

class GraphBarriers : public ::testing::Test {
 protected:
  void compile() {
    const Status status = graph.compile(device);
    ASSERT_TRUE(status.ok()) << status.error().message;
  }

  const PassPlan& planOf(std::string_view name) const {
    for (const PassPlan& pass : graph.compiled().passes) {
      if (graph.passName(pass.pass) == name) return pass;
    }
    ADD_FAILURE() << "pass " << name << " not compiled";
    return graph.compiled().exit;
  }

  std::vector<ImageBarrierPlan> imageBarriers(const PassPlan& pass) const {
    const auto& all = graph.compiled().imageBarriers;
    return {all.begin() + pass.imageBarriers.first,
            all.begin() + pass.imageBarriers.first + pass.imageBarriers.count};
  }
  std::vector<ImageBarrierPlan> imageBarriers(std::string_view pass) const {
    return imageBarriers(planOf(pass));
  }

  // A pass that writes `range` of `texture` with `access` (creating the texture if invalid).
  Texture writer(const std::string& name, Texture texture, Access access, Subresource range,
                 const TextureDesc& desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 64, 64, 4)) {
    return graph
        .addPass<Handles>(
            name,
            [&](Builder& b, Handles& h) {
              h.texture = texture.valid() ? texture : b.create(name + ".out", desc);
              h.texture = b.write(h.texture, access, range);
            },
            kNoExecute)
        .texture;
  }

  void sideEffectReader(const std::string& name, Texture texture, Access access, Subresource range) {
    graph.addPass<Handles>(
        name,
        [&](Builder& b, Handles& h) {
          h.texture = b.read(texture, access, range);
          b.sideEffect();
        },
        kNoExecute);
  }

  FrameGraph graph;
  test::MockGraphDevice device;
};

ImageBarrierPlan expected(uint32_t resource, uint32_t baseMip, uint32_t mips, uint32_t baseLayer,
                          uint32_t layers, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                          VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                          VkImageLayout newLayout) {
  return {resource, baseMip,   mips,      baseLayer, layers,   srcStage,
          dstStage, srcAccess, dstAccess, oldLayout, newLayout};
}

TEST_F(GraphBarriers, WriteMipZeroThenSampleMipZero) {
  const Texture written = writer("fill", {}, Access::StorageWriteCompute, Subresource::mip(0));
  sideEffectReader("sample", written, Access::SampledFragment, Subresource::mip(0));
  compile();
  const uint32_t r = graph.resourceOf(written);
  EXPECT_EQ(imageBarriers("fill"), (std::vector{expected(r, 0, 1, 0, 1, 0, 0, VK_IMAGE_LAYOUT_UNDEFINED,
                                                         kCompute, kStorageWrite, VK_IMAGE_LAYOUT_GENERAL)}));
  EXPECT_EQ(imageBarriers("sample"),
            (std::vector{expected(r, 0, 1, 0, 1, kCompute, kStorageWrite, VK_IMAGE_LAYOUT_GENERAL, kFragment,
                                  kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)}));
  EXPECT_EQ(graph.compiled().exit.imageBarriers.count, 0u) << "transients need no exit state";
}

TEST_F(GraphBarriers, MipChainDownsampleHasOneNarrowBarrierPerStep) {
  constexpr uint32_t kMips = 6;
  const auto desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 64, 64, kMips);
  Texture chain = writer("mip0", {}, Access::StorageWriteCompute, Subresource::mip(0), desc);
  for (uint32_t mip = 1; mip < kMips; ++mip) {
    chain = graph
                .addPass<Handles>(
                    "down" + std::to_string(mip),
                    [&](Builder& b, Handles& h) {
                      h.texture = b.read(chain, Access::SampledCompute, Subresource::mip(mip - 1));
                      h.texture = b.write(h.texture, Access::StorageWriteCompute, Subresource::mip(mip));
                    },
                    kNoExecute)
                .texture;
  }
  sideEffectReader("use", chain, Access::SampledCompute, Subresource::all());
  compile();
  const uint32_t r = graph.resourceOf(chain);
  for (uint32_t mip = 1; mip < kMips; ++mip) {
    // Reading mip-1 waits for its write; mip starts fresh. Neither touches other mips.
    EXPECT_EQ(imageBarriers("down" + std::to_string(mip)),
              (std::vector{expected(r, mip - 1, 1, 0, 1, kCompute, kStorageWrite, VK_IMAGE_LAYOUT_GENERAL,
                                    kCompute, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
                           expected(r, mip, 1, 0, 1, 0, 0, VK_IMAGE_LAYOUT_UNDEFINED, kCompute, kStorageWrite,
                                    VK_IMAGE_LAYOUT_GENERAL)}))
        << "mip " << mip;
  }
  // Mips 0..4 are already readable by compute: only the last mip needs a barrier.
  EXPECT_EQ(imageBarriers("use"),
            (std::vector{expected(r, kMips - 1, 1, 0, 1, kCompute, kStorageWrite, VK_IMAGE_LAYOUT_GENERAL,
                                  kCompute, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)}));
}

TEST_F(GraphBarriers, SixFaceWritesThenOneReadOfTheCube) {
  Texture cube;
  for (uint32_t face = 0; face < 6; ++face) {
    cube = graph
               .addPass<Handles>(
                   "face" + std::to_string(face),
                   [&](Builder& b, Handles& h) {
                     h.texture = cube.valid()
                                     ? cube
                                     : b.create("cube", TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, 32));
                     h.texture = b.colorAttachment(h.texture, {AttachmentLoad::Clear},
                                                   Subresource::mipLayer(0, face));
                   },
                   kNoExecute)
               .texture;
  }
  sideEffectReader("sample_cube", cube, Access::SampledFragment, Subresource::all());
  compile();
  const uint32_t r = graph.resourceOf(cube);
  for (uint32_t face = 0; face < 6; ++face) {
    EXPECT_EQ(imageBarriers("face" + std::to_string(face)),
              (std::vector{expected(r, 0, 1, face, 1, 0, 0, VK_IMAGE_LAYOUT_UNDEFINED, kColorOutput,
                                    kColorReadWrite, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL)}));
  }
  EXPECT_EQ(imageBarriers("sample_cube"),
            (std::vector{expected(r, 0, 1, 0, 6, kColorOutput, kColorWrite,
                                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kFragment, kSampled,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)}))
      << "one barrier over all six faces";
  // Each face is cleared and read later: CLEAR + STORE.
  for (const AttachmentPlan& attachment : graph.compiled().attachments) {
    EXPECT_EQ(attachment.load, VK_ATTACHMENT_LOAD_OP_CLEAR);
    EXPECT_EQ(attachment.store, VK_ATTACHMENT_STORE_OP_STORE);
  }
}

TEST_F(GraphBarriers, ReadAfterReadNeedsNoBarrier) {
  const Texture written = writer("fill", {}, Access::StorageWriteCompute, Subresource::all());
  sideEffectReader("first", written, Access::SampledFragment, Subresource::all());
  sideEffectReader("second", written, Access::SampledFragment, Subresource::all());
  compile();
  EXPECT_EQ(imageBarriers("first").size(), 1u);
  EXPECT_TRUE(imageBarriers("second").empty());
}

TEST_F(GraphBarriers, ReadInANewStageWaitsForTheWriteAgain) {
  const Texture written = writer("fill", {}, Access::StorageWriteCompute, Subresource::all());
  sideEffectReader("compute_read", written, Access::SampledCompute, Subresource::all());
  sideEffectReader("fragment_read", written, Access::SampledFragment, Subresource::all());
  compile();
  const uint32_t r = graph.resourceOf(written);
  EXPECT_EQ(imageBarriers("fragment_read"),
            (std::vector{expected(r, 0, 4, 0, 1, kCompute, 0, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                  kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)}));
}

TEST_F(GraphBarriers, UnreadPassIsCulledWithItsResources) {
  const Texture unused = writer("unused", {}, Access::StorageWriteCompute, Subresource::all());
  const Texture used = writer("used", {}, Access::StorageWriteCompute, Subresource::all());
  sideEffectReader("present", used, Access::SampledFragment, Subresource::all());
  compile();
  const CompiledGraph& plan = graph.compiled();
  ASSERT_EQ(plan.culledPasses.size(), 1u);
  EXPECT_EQ(graph.passName(plan.culledPasses[0]), "unused");
  EXPECT_EQ(plan.passes.size(), 2u);
  const uint32_t r = graph.resourceOf(unused);
  EXPECT_TRUE(plan.resources[r].culled);
  EXPECT_EQ(plan.resources[r].heap, kInvalidIndex) << "a culled resource gets no memory";
  for (const ImageBarrierPlan& barrier : plan.imageBarriers) EXPECT_NE(barrier.resource, r);
  EXPECT_FALSE(plan.resources[graph.resourceOf(used)].culled);
}

TEST_F(GraphBarriers, SideEffectPassIsNeverCulled) {
  graph.addPass<Handles>(
      "upload", [](Builder& b, Handles&) { b.sideEffect(); }, kNoExecute);
  compile();
  EXPECT_EQ(graph.compiled().passes.size(), 1u);
  EXPECT_TRUE(graph.compiled().culledPasses.empty());
}

TEST_F(GraphBarriers, ImportedImageEndsInItsExitState) {
  ImportedTexture host;
  host.image = reinterpret_cast<VkImage>(uintptr_t(0x1234));
  host.desc = TextureDesc::image2D(VK_FORMAT_B8G8R8A8_UNORM, 128, 64);
  host.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  host.entry = {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT};
  host.hasExit = true;
  host.exit = {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT};
  const Texture target = graph.importTexture("backbuffer", host);
  graph.addPass<Handles>(
      "draw", [&](Builder& b, Handles& h) { h.texture = b.colorAttachment(target); }, kNoExecute);
  compile();
  const uint32_t r = graph.resourceOf(target);
  EXPECT_EQ(imageBarriers("draw"),
            (std::vector{expected(r, 0, 1, 0, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0,
                                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorOutput, kColorReadWrite,
                                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL)}));
  EXPECT_EQ(
      imageBarriers(graph.compiled().exit),
      (std::vector{expected(r, 0, 1, 0, 1, kColorOutput, kColorWrite,
                            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                            VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)}));
  EXPECT_EQ(graph.compiled().passes.size(), 1u) << "writing an imported image is visible: not culled";
  ASSERT_EQ(graph.compiled().attachments.size(), 1u);
  EXPECT_EQ(graph.compiled().attachments[0].load, VK_ATTACHMENT_LOAD_OP_LOAD) << "imported content is kept";
  EXPECT_EQ(graph.compiled().attachments[0].store, VK_ATTACHMENT_STORE_OP_STORE);
}

// A host's 16 x 16 RGBA16F storage image entering in `entry`.
ImportedTexture hostStorageImage(uintptr_t handle, const ResourceState& entry) {
  ImportedTexture host;
  host.image = reinterpret_cast<VkImage>(handle);
  host.desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 16, 16);
  host.usage = VK_IMAGE_USAGE_STORAGE_BIT;
  host.entry = entry;
  return host;
}

TEST_F(GraphBarriers, ImportedImageWithoutExitReturnsToItsEntryState) {
  const ImportedTexture host =
      hostStorageImage(0x5678, {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kFragment, kSampled});
  const Texture target = graph.importTexture("host_env", host);
  writer("overwrite", target, Access::StorageWriteCompute, Subresource::all());
  compile();
  const uint32_t r = graph.resourceOf(target);
  EXPECT_EQ(imageBarriers(graph.compiled().exit),
            (std::vector{expected(r, 0, 1, 0, 1, kCompute, kStorageWrite, VK_IMAGE_LAYOUT_GENERAL, kFragment,
                                  kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)}));
}

// Issue 30: an image imported from UNDEFINED with no exit was returned to UNDEFINED, 30
// validation errors a frame (VUID-VkImageMemoryBarrier2-newLayout-01198). It is left as
// its last use left it.
TEST_F(GraphBarriers, AnUndefinedEntryWithoutExitIsLeftAsItsLastUseLeftIt) {
  const ImportedTexture host = hostStorageImage(0x9abc, {});  // UNDEFINED, nothing pending
  const Texture target = graph.importTexture("scratch", host);
  writer("fill", target, Access::StorageWriteCompute, Subresource::all());
  compile();
  EXPECT_TRUE(imageBarriers(graph.compiled().exit).empty());
  for (const ImageBarrierPlan& barrier : graph.compiled().imageBarriers)
    EXPECT_NE(barrier.newLayout, VK_IMAGE_LAYOUT_UNDEFINED);
}

// An exit state of UNDEFINED (or PREINITIALIZED) is refused at compile, naming the image
// and the pass that last uses it.
TEST_F(GraphBarriers, AnUndefinedExitLayoutIsACompileErrorNamingTheImageAndItsPass) {
  for (const VkImageLayout layout : {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_PREINITIALIZED}) {
    FrameGraph local;
    ImportedTexture host = hostStorageImage(0xdef0, {});
    host.hasExit = true;
    host.exit = {layout, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    const Texture target = local.importTexture("host.color", host);
    local.addPass<Handles>(
        "shade",
        [&](Builder& b, Handles& h) {
          h.texture = b.write(target, Access::StorageWriteCompute, Subresource::all());
        },
        kNoExecute);
    const Status status = local.compile(device);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("resource 'host.color'"), std::string::npos)
        << status.error().message;
    EXPECT_NE(status.error().message.find("its last pass is 'shade'"), std::string::npos)
        << status.error().message;
    EXPECT_NE(status.error().message.find(layout == VK_IMAGE_LAYOUT_UNDEFINED ? "exit layout UNDEFINED"
                                                                              : "exit layout PREINITIALIZED"),
              std::string::npos)
        << status.error().message;
  }
}

TEST_F(GraphBarriers, UntouchedSubresourcesGetNoBarrier) {
  const Texture written = writer("face2", {}, Access::StorageWriteCompute, Subresource::mipLayer(1, 2),
                                 TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, 32, 3));
  sideEffectReader("read", written, Access::SampledCompute, Subresource::mipLayer(1, 2));
  compile();
  for (const ImageBarrierPlan& barrier : graph.compiled().imageBarriers) {
    EXPECT_EQ(barrier.baseMip, 1u);
    EXPECT_EQ(barrier.mipCount, 1u);
    EXPECT_EQ(barrier.baseLayer, 2u);
    EXPECT_EQ(barrier.layerCount, 1u);
  }
  EXPECT_EQ(graph.compiled().imageBarriers.size(), 2u);
}

// A canonical form of a plan that does not depend on declaration order: per pass name,
// its barriers with resource names instead of indices.
using CanonicalBarrier = std::tuple<std::string, uint32_t, uint32_t, uint32_t, uint32_t, uint64_t, uint64_t,
                                    uint64_t, uint64_t, int, int>;
std::map<std::string, std::vector<CanonicalBarrier>> canonical(const FrameGraph& graph) {
  std::map<std::string, std::vector<CanonicalBarrier>> result;
  for (const PassPlan& pass : graph.compiled().passes) {
    auto& list = result[std::string(graph.passName(pass.pass))];
    for (uint32_t i = 0; i < pass.imageBarriers.count; ++i) {
      const ImageBarrierPlan& b = graph.compiled().imageBarriers[pass.imageBarriers.first + i];
      list.emplace_back(std::string(graph.resourceName(b.resource)), b.baseMip, b.mipCount, b.baseLayer,
                        b.layerCount, b.srcStage, b.dstStage, b.srcAccess, b.dstAccess, int(b.oldLayout),
                        int(b.newLayout));
    }
    std::sort(list.begin(), list.end());
  }
  return result;
}

TEST(GraphOrder, ShuffledIndependentPassesGiveEquivalentPlans) {
  // Four independent chains (fill -> downsample -> refill), interleaved at random, then
  // one pass that reads them all (so no chain's memory is aliased with another's).
  struct Step {
    int chain, stage;
  };
  std::vector<Step> steps;
  for (int chain = 0; chain < 4; ++chain) {
    for (int stage = 0; stage < 3; ++stage) steps.push_back({chain, stage});
  }
  std::map<std::string, std::vector<CanonicalBarrier>> reference;
  std::mt19937 random(1234);
  test::MockGraphDevice device;
  for (int trial = 0; trial < 20; ++trial) {
    // Shuffle, then restore each chain's own order: an interleaving of the chains.
    std::shuffle(steps.begin(), steps.end(), random);
    std::vector<int> nextStage(4, 0);
    for (Step& step : steps) step.stage = nextStage[step.chain]++;

    FrameGraph graph;
    std::vector<Texture> latest(4);
    for (const Step& step : steps) {
      const std::string name = "chain" + std::to_string(step.chain) + ".stage" + std::to_string(step.stage);
      latest[step.chain] =
          graph
              .addPass<Handles>(
                  name,
                  [&](Builder& b, Handles& h) {
                    Texture& t = latest[step.chain];
                    if (step.stage == 0) {
                      h.texture = b.create("image" + std::to_string(step.chain),
                                           TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 16, 2));
                      h.texture = b.write(h.texture, Access::StorageWriteCompute, Subresource::mip(0));
                    } else if (step.stage == 1) {
                      h.texture = b.read(t, Access::SampledCompute, Subresource::mip(0));
                      h.texture = b.write(h.texture, Access::StorageWriteCompute, Subresource::mip(1));
                    } else {
                      h.texture = b.read(t, Access::SampledCompute, Subresource::mip(1));
                      h.texture = b.write(h.texture, Access::StorageWriteCompute, Subresource::mip(0));
                    }
                  },
                  kNoExecute)
              .texture;
    }
    graph.addPass<Handles>(
        "present",
        [&](Builder& b, Handles&) {
          for (const Texture& t : latest) (void)b.read(t, Access::SampledFragment);
          b.sideEffect();
        },
        kNoExecute);
    const Status status = graph.compile(device);
    ASSERT_TRUE(status.ok()) << status.error().message;
    const auto plan = canonical(graph);
    if (trial == 0) {
      reference = plan;
      EXPECT_EQ(reference.size(), 13u);
    } else {
      EXPECT_EQ(plan, reference) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace prism::graph

namespace prism::graph {
namespace {

TEST_F(GraphBarriers, PersistentTextureRestsBetweenFrames) {
  const auto desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 16, 16);
  // Frame 1: nothing survives yet; the write is kept (it is visible next frame).
  Texture history;
  graph.addPass<Handles>(
      "accumulate",
      [&](Builder& b, Handles& h) {
        history = b.persistent("history", desc);
        h.texture = b.write(history, Access::StorageWriteCompute);
      },
      kNoExecute);
  compile();
  const uint32_t r = graph.resourceOf(history);
  ASSERT_EQ(graph.compiled().passes.size(), 1u);
  EXPECT_EQ(imageBarriers("accumulate"),
            (std::vector{expected(r, 0, 1, 0, 1, 0, 0, VK_IMAGE_LAYOUT_UNDEFINED, kCompute, kStorageWrite,
                                  VK_IMAGE_LAYOUT_GENERAL)}));
  EXPECT_EQ(
      imageBarriers(graph.compiled().exit),
      (std::vector{expected(r, 0, 1, 0, 1, kCompute, kStorageWrite, VK_IMAGE_LAYOUT_GENERAL,
                            kCompute | kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)}));
  EXPECT_EQ(graph.compiled().resources[r].heap, kInvalidIndex) << "persistent textures are never aliased";

  // Frame 2: it survived and rests readable; sampling it in compute needs no barrier.
  graph.reset();
  device.persistent.insert("history");
  graph.addPass<Handles>(
      "use",
      [&](Builder& b, Handles& h) {
        h.texture = b.read(b.persistent("history", desc), Access::SampledCompute);
        b.sideEffect();
      },
      kNoExecute);
  compile();
  EXPECT_TRUE(imageBarriers("use").empty());
  EXPECT_TRUE(imageBarriers(graph.compiled().exit).empty());
}

}  // namespace
}  // namespace prism::graph
