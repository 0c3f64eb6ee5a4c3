// A compute + graphics frame graph on lavapipe with synchronization validation: fill
// mip 0, downsample the chain mip by mip, draw one level through a view of the whole
// chain, copy the picture into a host buffer. Checked against a CPU reference, and
// rebuilt for 100 frames without creating Vulkan objects after the first.
#include <cstring>
#include <vector>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "passes/fill_pattern.hpp"
#include "prism/graph/frame_graph.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/try.hpp"
#include "vk/commands.hpp"
#include "vk/context_state.hpp"
#include "vk/pipelines.hpp"

namespace prism::graph {
namespace {

constexpr uint32_t kSize = 32;
constexpr uint32_t kMips = 6;      // 32 .. 1
constexpr uint32_t kShownMip = 2;  // drawn at its own size: 8 x 8
constexpr uint32_t kShownSize = kSize >> kShownMip;
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

using Texel = std::array<float, 4>;

// The CPU reference: the same gradient and the same box filter, in the same order.
std::vector<std::vector<Texel>> referenceChain() {
  std::vector<std::vector<Texel>> chain(kMips);
  chain[0].resize(kSize * kSize);
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      chain[0][y * kSize + x] = {float(x) / kSize, float(y) / kSize, float(x + y) / kSize,
                                 float(kSize) / kSize};
    }
  }
  for (uint32_t mip = 1; mip < kMips; ++mip) {
    const uint32_t size = kSize >> mip, parent = size * 2;
    chain[mip].resize(size * size);
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        for (int c = 0; c < 4; ++c) {
          auto at = [&](uint32_t px, uint32_t py) { return chain[mip - 1][py * parent + px][c]; };
          const float a = at(2 * x, 2 * y), b = at(2 * x + 1, 2 * y), d0 = at(2 * x, 2 * y + 1),
                      d1 = at(2 * x + 1, 2 * y + 1);
          chain[mip][y * size + x][c] = ((a + b) + (d0 + d1)) * 0.25f;
        }
      }
    }
  }
  return chain;
}

// Pipelines and descriptor sets the passes use, made once (not per frame).
struct Pipelines {
  vk::DescriptorSetLayout storageLayout, downsampleLayout, showLayout;
  vk::PipelineLayout gradientLayout, downsamplePipelineLayout, showPipelineLayout;
  vk::Pipeline gradient, downsample, show;
  vk::DescriptorPool pool;
  VkDescriptorSet gradientSet = VK_NULL_HANDLE, showSet = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> downsampleSets;
  vk::Sampler nearest;

  static Result<Pipelines> create(vk::ContextState& state) {
    Pipelines p;
    const VkDescriptorSetLayoutBinding storage{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
                                               VK_SHADER_STAGE_COMPUTE_BIT};
    const VkDescriptorSetLayoutBinding downsample[] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT}};
    const VkDescriptorSetLayoutBinding show{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                            VK_SHADER_STAGE_FRAGMENT_BIT};
    PRISM_TRY_ASSIGN(p.storageLayout,
                     vk::createDescriptorSetLayout(state, {&storage, 1}, "test.storage_layout"));
    PRISM_TRY_ASSIGN(p.downsampleLayout,
                     vk::createDescriptorSetLayout(state, downsample, "test.downsample_layout"));
    PRISM_TRY_ASSIGN(p.showLayout, vk::createDescriptorSetLayout(state, {&show, 1}, "test.show_layout"));
    const VkDescriptorSetLayout storageSet = p.storageLayout.get(), downsampleSet = p.downsampleLayout.get(),
                                showSet = p.showLayout.get();
    const VkPushConstantRange lod{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(float)};
    PRISM_TRY_ASSIGN(p.gradientLayout,
                     vk::createPipelineLayout(state, {&storageSet, 1}, {}, "test.gradient"));
    PRISM_TRY_ASSIGN(p.downsamplePipelineLayout,
                     vk::createPipelineLayout(state, {&downsampleSet, 1}, {}, "test.downsample"));
    PRISM_TRY_ASSIGN(p.showPipelineLayout,
                     vk::createPipelineLayout(state, {&showSet, 1}, {&lod, 1}, "test.show"));
    PRISM_TRY_ASSIGN(p.gradient, vk::createComputePipeline(state, p.gradientLayout.get(),
                                                           "test_gradient.comp", "test.gradient"));
    PRISM_TRY_ASSIGN(p.downsample, vk::createComputePipeline(state, p.downsamplePipelineLayout.get(),
                                                             "test_downsample.comp", "test.downsample"));
    vk::GraphicsPipelineDesc showDesc;
    showDesc.vertexShader = "fullscreen.vert";
    showDesc.fragmentShader = "test_show_mip.frag";
    showDesc.colorFormats = {kFormat};
    showDesc.depthFormat = VK_FORMAT_D32_SFLOAT;
    showDesc.depthTest = showDesc.depthWrite = true;
    PRISM_TRY_ASSIGN(p.show,
                     vk::createGraphicsPipeline(state, p.showPipelineLayout.get(), showDesc, "test.show"));

    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kMips},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kMips}};
    PRISM_TRY_ASSIGN(p.pool, vk::createDescriptorPool(state, kMips + 1, sizes, "test.pool"));
    PRISM_TRY_ASSIGN(p.gradientSet,
                     vk::allocateDescriptorSet(state, p.pool.get(), storageSet, "test.gradient"));
    PRISM_TRY_ASSIGN(p.showSet, vk::allocateDescriptorSet(state, p.pool.get(), showSet, "test.show"));
    for (uint32_t mip = 1; mip < kMips; ++mip) {
      PRISM_TRY_ASSIGN(VkDescriptorSet set,
                       vk::allocateDescriptorSet(state, p.pool.get(), downsampleSet, "test.downsample"));
      p.downsampleSets.push_back(set);
    }
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = sampler.minFilter = VK_FILTER_NEAREST;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.maxLod = VK_LOD_CLAMP_NONE;
    PRISM_TRY_ASSIGN(p.nearest, vk::createSampler(state, sampler, "test.nearest"));
    return p;
  }
};

void writeImage(vk::ContextState& state, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                VkImageView view, VkSampler sampler, VkImageLayout layout) {
  const VkDescriptorImageInfo image{sampler, view, layout};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pImageInfo = &image;
  state.vk.vkUpdateDescriptorSets(state.device, 1, &write, 0, nullptr);
}

// Declares the whole frame: gradient -> downsample x5 -> show -> readback.
void declareFrame(FrameGraph& graph, vk::ContextState& state, const Pipelines& p, VkBuffer readback) {
  struct Chain {
    Texture texture;
  };
  const Texture mip0 =
      graph
          .addPass<Chain>(
              "gradient",
              [&](Builder& b, Chain& d) {
                d.texture = b.create("chain", TextureDesc::image2D(kFormat, kSize, kSize, kMips));
                d.texture = b.write(d.texture, Access::StorageWriteCompute, Subresource::mip(0));
              },
              [&state, &p](const Chain& d, PassContext& pass) {
                writeImage(state, p.gradientSet, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                           pass.view(d.texture, Subresource::mip(0)), VK_NULL_HANDLE,
                           VK_IMAGE_LAYOUT_GENERAL);
                state.vk.vkCmdBindPipeline(pass.commands(), VK_PIPELINE_BIND_POINT_COMPUTE, p.gradient.get());
                state.vk.vkCmdBindDescriptorSets(pass.commands(), VK_PIPELINE_BIND_POINT_COMPUTE,
                                                 p.gradientLayout.get(), 0, 1, &p.gradientSet, 0, nullptr);
                state.vk.vkCmdDispatch(pass.commands(), kSize / 8, kSize / 8, 1);
              })
          .texture;

  Texture chain = mip0;
  for (uint32_t mip = 1; mip < kMips; ++mip) {
    chain =
        graph
            .addPass<Chain>(
                "downsample" + std::to_string(mip),
                [&](Builder& b, Chain& d) {
                  d.texture = b.read(chain, Access::SampledCompute, Subresource::mip(mip - 1));
                  d.texture = b.write(d.texture, Access::StorageWriteCompute, Subresource::mip(mip));
                },
                [&state, &p, mip](const Chain& d, PassContext& pass) {
                  const VkDescriptorSet set = p.downsampleSets[mip - 1];
                  writeImage(state, set, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                             pass.view(d.texture, Subresource::mip(mip - 1)), p.nearest.get(),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
                  writeImage(state, set, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                             pass.view(d.texture, Subresource::mip(mip)), VK_NULL_HANDLE,
                             VK_IMAGE_LAYOUT_GENERAL);
                  const uint32_t groups = std::max(1u, (kSize >> mip) / 8 + ((kSize >> mip) % 8 != 0));
                  state.vk.vkCmdBindPipeline(pass.commands(), VK_PIPELINE_BIND_POINT_COMPUTE,
                                             p.downsample.get());
                  state.vk.vkCmdBindDescriptorSets(pass.commands(), VK_PIPELINE_BIND_POINT_COMPUTE,
                                                   p.downsamplePipelineLayout.get(), 0, 1, &set, 0, nullptr);
                  state.vk.vkCmdDispatch(pass.commands(), groups, groups, 1);
                })
            .texture;
  }

  struct Show {
    Texture chain, picture, depth;
  };
  const Show& show = graph.addPass<Show>(
      "show",
      [&](Builder& b, Show& d) {
        d.chain = b.read(chain, Access::SampledFragment);
        d.picture = b.create("picture", TextureDesc::image2D(kFormat, kShownSize, kShownSize));
        d.picture = b.colorAttachment(d.picture, {AttachmentLoad::Clear});
        d.depth = b.depthAttachment(
            b.create("depth", TextureDesc::image2D(VK_FORMAT_D32_SFLOAT, kShownSize, kShownSize)));
      },
      [&state, &p](const Show& d, PassContext& pass) {
        writeImage(state, p.showSet, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, pass.view(d.chain),
                   p.nearest.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        const float lod = float(kShownMip);
        const VkViewport viewport{0, 0, float(kShownSize), float(kShownSize), 0, 1};
        const VkRect2D scissor{{0, 0}, {kShownSize, kShownSize}};
        const VkCommandBuffer cmd = pass.commands();
        state.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.show.get());
        state.vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.showPipelineLayout.get(), 0,
                                         1, &p.showSet, 0, nullptr);
        state.vk.vkCmdPushConstants(cmd, p.showPipelineLayout.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                    sizeof(lod), &lod);
        state.vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
        state.vk.vkCmdSetScissor(cmd, 0, 1, &scissor);
        state.vk.vkCmdDraw(cmd, 3, 1, 0, 0);
      });

  ImportedBuffer host;
  host.buffer = readback;
  host.desc = {kShownSize * kShownSize * sizeof(Texel)};
  host.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  host.hasExit = true;
  host.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
  const Buffer target = graph.importBuffer("readback", host);
  struct Copy {
    Texture picture;
    Buffer target;
  };
  graph.addPass<Copy>(
      "readback",
      [&](Builder& b, Copy& d) {
        d.picture = b.read(show.picture, Access::TransferSrc);
        d.target = b.write(target, Access::TransferDst);
      },
      [&state](const Copy& d, PassContext& pass) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {kShownSize, kShownSize, 1};
        state.vk.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.picture),
                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pass.buffer(d.target), 1,
                                        &region);
      });
}

class GraphExecution : public test::GpuTest {
 protected:
  void SetUp() override {
    test::GpuTest::SetUp();
    auto pipelines = Pipelines::create(state());
    ASSERT_TRUE(pipelines.ok()) << pipelines.error().message;
    pipelines_ = std::make_unique<Pipelines>(std::move(pipelines).value());
    auto readback = vk::createBuffer(state(),
                                     {kShownSize * kShownSize * sizeof(Texel),
                                      VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
                                     "test.readback");
    ASSERT_TRUE(readback.ok()) << readback.error().message;
    readback_ = std::move(readback).value();
    resources_ = std::make_unique<GraphResources>(context());
  }
  void TearDown() override {
    resources_.reset();
    pipelines_.reset();
    readback_.reset();
    test::GpuTest::TearDown();
  }

  // Declares, compiles and runs one frame; returns the picture.
  std::vector<Texel> runFrame(FrameGraph& graph) {
    graph.reset();
    std::memset(readback_.mapped(), 0, readback_.size());
    declareFrame(graph, state(), *pipelines_, readback_.get());
    if (Status compiled = graph.compile(*resources_); !compiled) {
      ADD_FAILURE() << compiled.error().message;
      return {};
    }
    Status executed;
    const Status submitted = vk::submitOneShot(
        state(), "test.frame", [&](VkCommandBuffer cmd) { executed = graph.execute(*resources_, cmd); });
    EXPECT_TRUE(executed.ok()) << executed.error().message;
    EXPECT_TRUE(submitted.ok()) << submitted.error().message;
    std::vector<Texel> picture(kShownSize * kShownSize);
    std::memcpy(picture.data(), readback_.mapped(), readback_.size());
    return picture;
  }

  std::unique_ptr<Pipelines> pipelines_;
  vk::Buffer readback_;
  std::unique_ptr<GraphResources> resources_;
};

TEST_F(GraphExecution, MatchesTheCpuReference) {
  FrameGraph graph;
  const std::vector<Texel> picture = runFrame(graph);
  ASSERT_EQ(picture.size(), kShownSize * kShownSize);
  const auto reference = referenceChain();
  for (uint32_t i = 0; i < picture.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      ASSERT_NEAR(picture[i][c], reference[kShownMip][i][c], 1e-6f) << "texel " << i << " channel " << c;
    }
  }
  EXPECT_TRUE(graph.compiled().culledPasses.empty());
  EXPECT_EQ(graph.compiled().passes.size(), kMips + 2);
}

TEST_F(GraphExecution, TimestampsGiveEveryPassAGpuTime) {
  resources_->enableTimestamps(true);
  FrameGraph graph;
  ASSERT_EQ(runFrame(graph).size(), kShownSize * kShownSize);
  auto timings = resources_->passTimings();
  ASSERT_TRUE(timings.ok()) << timings.error().message;
  ASSERT_EQ(timings->size(), graph.compiled().passes.size());
  double total = 0.0;
  for (size_t i = 0; i < timings->size(); ++i) {
    EXPECT_EQ((*timings)[i].pass, graph.passName(graph.compiled().passes[i].pass));
    EXPECT_GE((*timings)[i].milliseconds, 0.0);
    total += (*timings)[i].milliseconds;
  }
  EXPECT_GT(total, 0.0);
}

TEST_F(GraphExecution, HundredFramesCreateNothingAfterTheFirst) {
  FrameGraph graph;
  const auto reference = referenceChain();
  GraphResourceStats afterFirst;
  uint64_t reservedAfterFirst = 0;
  for (int frame = 0; frame < 100; ++frame) {
    const std::vector<Texel> picture = runFrame(graph);
    ASSERT_EQ(picture.size(), kShownSize * kShownSize);
    ASSERT_NEAR(picture[5][1], reference[kShownMip][5][1], 1e-6f) << "frame " << frame;
    if (frame == 0) {
      afterFirst = resources_->stats();
      reservedAfterFirst = context().deviceBytesReserved();
      EXPECT_GT(afterFirst.imagesCreated, 0u);
      EXPECT_GT(afterFirst.imageViewsCreated, 0u);
      EXPECT_GT(afterFirst.heapsAllocated, 0u);
    }
  }
  const GraphResourceStats& now = resources_->stats();
  EXPECT_EQ(now.imagesCreated, afterFirst.imagesCreated);
  EXPECT_EQ(now.imageViewsCreated, afterFirst.imageViewsCreated);
  EXPECT_EQ(now.buffersCreated, afterFirst.buffersCreated);
  EXPECT_EQ(now.heapsAllocated, afterFirst.heapsAllocated);
  EXPECT_EQ(context().deviceBytesReserved(), reservedAfterFirst);
}

TEST_F(GraphExecution, PersistentTextureKeepsItsContentAcrossFrames) {
  constexpr uint32_t kHistory = 8, kSeed = 99;
  const auto desc = TextureDesc::image2D(VK_FORMAT_R32G32B32A32_UINT, kHistory, kHistory);
  auto fill = passes::FillPattern::create(state());
  ASSERT_TRUE(fill.ok()) << fill.error().message;
  auto readback = vk::createBuffer(
      state(), {kHistory * kHistory * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUsage::Readback},
      "test.history_readback");
  ASSERT_TRUE(readback.ok());
  std::memset(readback->mapped(), 0, readback->size());
  struct One {
    Texture history;
    Buffer target;
  };
  auto run = [&](FrameGraph& graph) {
    ASSERT_TRUE(graph.compile(*resources_).ok());
    const Status executed = executeOneShot(state(), graph, *resources_, "test.frame");
    ASSERT_TRUE(executed.ok()) << executed.error().message;
  };

  // Frame 1 writes the history; nothing reads it this frame, yet it is kept.
  FrameGraph first;
  first.addPass<One>(
      "write_history",
      [&](Builder& b, One& d) {
        d.history = b.write(b.persistent("history", desc), Access::StorageWriteCompute);
      },
      [&](const One& d, PassContext& pass) {
        fill->record(pass.commands(), pass.view(d.history), {kHistory, kHistory}, kSeed);
      });
  run(first);
  EXPECT_TRUE(resources_->persistentExists("history", desc));
  const VkImage image = resources_->persistentImage("history");

  // Frame 2 only copies it out.
  FrameGraph second;
  ImportedBuffer host;
  host.buffer = readback->get();
  host.desc = {readback->size()};
  host.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  host.hasExit = true;
  host.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
  second.addPass<One>(
      "read_history",
      [&](Builder& b, One& d) {
        d.history = b.read(b.persistent("history", desc), Access::TransferSrc);
        d.target = b.write(b.importBuffer("readback", host), Access::TransferDst);
      },
      [&](const One& d, PassContext& pass) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {kHistory, kHistory, 1};
        state().vk.vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.history),
                                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pass.buffer(d.target), 1,
                                          &region);
      });
  run(second);
  EXPECT_EQ(resources_->persistentImage("history"), image) << "the same image, not a new one";
  const auto* words = reinterpret_cast<const uint32_t*>(readback->mapped());
  for (uint32_t y = 0; y < kHistory; ++y) {
    for (uint32_t x = 0; x < kHistory; ++x) {
      const auto want = passes::fillPatternTexel(x, y, kSeed);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(words[(y * kHistory + x) * 4 + c], want[c]) << x << "," << y;
    }
  }
}

TEST_F(GraphExecution, BadHandleInExecuteIsAnErrorNamingThePass) {
  FrameGraph graph;
  struct Nothing {};
  graph.addPass<Nothing>(
      "confused", [](Builder& b, Nothing&) { b.sideEffect(); },
      [](const Nothing&, PassContext& pass) { EXPECT_EQ(pass.image(Texture{}), VK_NULL_HANDLE); });
  ASSERT_TRUE(graph.compile(*resources_).ok());
  Status executed;
  ASSERT_TRUE(vk::submitOneShot(state(), "test.frame", [&](VkCommandBuffer cmd) {
                executed = graph.execute(*resources_, cmd);
              }).ok());
  ASSERT_FALSE(executed.ok());
  EXPECT_NE(executed.error().message.find("pass 'confused': invalid handle"), std::string::npos)
      << executed.error().message;
}

}  // namespace
}  // namespace prism::graph

namespace prism::graph {
namespace {

// A pass that resolves a texture another pass declared gets no barrier for it: execute
// refuses it, naming both, before the pass can record a use of it.
TEST_F(GraphExecution, ResolvingAHandleThePassDidNotDeclareIsAnError) {
  FrameGraph graph;
  struct Written {
    Texture target;
  };
  const Written& written = graph.addPass<Written>(
      "writer",
      [](Builder& b, Written& d) {
        d.target = b.create("target", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 4, 4));
        d.target = b.write(d.target, Access::TransferDst);
        b.sideEffect();
      },
      [](const Written&, PassContext&) {});
  const Texture target = written.target;
  VkImage resolved = VK_NULL_HANDLE;
  struct Nothing {};
  graph.addPass<Nothing>(
      "sneaky", [](Builder& b, Nothing&) { b.sideEffect(); },
      [&](const Nothing&, PassContext& pass) { resolved = pass.image(target); });
  ASSERT_TRUE(graph.compile(*resources_).ok());
  Status executed;
  ASSERT_TRUE(vk::submitOneShot(state(), "test.frame", [&](VkCommandBuffer cmd) {
                executed = graph.execute(*resources_, cmd);
              }).ok());
  ASSERT_FALSE(executed.ok());
  EXPECT_EQ(resolved, VK_NULL_HANDLE);
  EXPECT_NE(executed.error().message.find("pass 'sneaky': resource 'target' was not declared by this pass"),
            std::string::npos)
      << executed.error().message;
}

}  // namespace
}  // namespace prism::graph

namespace prism::graph {
namespace {

// The views a pass declared exist before any command is recorded: resolving one in
// execute creates nothing.
TEST_F(GraphExecution, DeclaredViewsAreMadeBeforeRecording) {
  FrameGraph graph;
  struct Written {
    Texture target;
  };
  uint64_t viewsBefore = 0, viewsAfter = 0;
  VkImageView resolved = VK_NULL_HANDLE;
  graph.addPass<Written>(
      "writer",
      [](Builder& b, Written& d) {
        d.target = b.create("target", TextureDesc::cube(VK_FORMAT_R32G32B32A32_SFLOAT, 4, 3));
        d.target = b.write(d.target, Access::StorageWriteCompute, Subresource::mip(1));
        b.sideEffect();
      },
      [&](const Written& d, PassContext& pass) {
        viewsBefore = resources_->stats().imageViewsCreated;
        resolved = pass.view(d.target, Subresource::mip(1));
        viewsAfter = resources_->stats().imageViewsCreated;
      });
  ASSERT_TRUE(graph.compile(*resources_).ok());
  const uint64_t atStart = resources_->stats().imageViewsCreated;
  Status executed;
  ASSERT_TRUE(vk::submitOneShot(state(), "test.frame", [&](VkCommandBuffer cmd) {
                executed = graph.execute(*resources_, cmd);
              }).ok());
  ASSERT_TRUE(executed.ok()) << executed.error().message;
  EXPECT_NE(resolved, VK_NULL_HANDLE);
  EXPECT_EQ(viewsBefore, atStart + 1) << "the declared view was made before the pass ran";
  EXPECT_EQ(viewsAfter, viewsBefore) << "resolving it in execute made nothing";
}

}  // namespace
}  // namespace prism::graph
