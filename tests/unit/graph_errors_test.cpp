// Misuse is an error at declare/compile time, naming pass, resource and the line.
#include <gtest/gtest.h>

#include "mock_graph_device.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

struct Handles {
  Texture texture;
};
constexpr auto kNoExecute = [](const Handles&, PassContext&) {};

// Compiles and expects failure whose message holds every one of `parts`.
void expectError(FrameGraph& graph, std::initializer_list<std::string> parts) {
  test::MockGraphDevice device;
  const Status status = graph.compile(device);
  ASSERT_FALSE(status.ok()) << "compile should fail";
  for (const std::string& part : parts) {
    EXPECT_NE(status.error().message.find(part), std::string::npos)
        << "missing '" << part << "' in: " << status.error().message;
  }
}

std::string here(int line) { return "graph_errors_test.cpp:" + std::to_string(line); }

TEST(GraphErrors, ReadingANeverWrittenResource) {
  FrameGraph graph;
  int line = 0;
  graph.addPass<Handles>(
      "blur",
      [&](Builder& b, Handles& h) {
        h.texture = b.create("scratch", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 8));
        line = __LINE__ + 1;
        h.texture = b.read(h.texture, Access::SampledCompute);
        b.sideEffect();
      },
      kNoExecute);
  expectError(graph, {"pass 'blur'", "resource 'scratch'", here(line), "no pass has written"});
}

TEST(GraphErrors, WritingAReadOnlyImport) {
  FrameGraph graph;
  ImportedTexture host;
  host.image = reinterpret_cast<VkImage>(uintptr_t(0x42));
  host.desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8);
  host.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  host.entry = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
  host.readOnly = true;
  const Texture environment = graph.importTexture("host_environment", host);
  int line = 0;
  graph.addPass<Handles>(
      "scribble",
      [&](Builder& b, Handles& h) {
        line = __LINE__ + 1;
        h.texture = b.write(environment, Access::StorageWriteCompute);
      },
      kNoExecute);
  expectError(graph, {"pass 'scribble'", "resource 'host_environment'", here(line), "imported read-only"});
}

TEST(GraphErrors, UsageTheFormatDoesNotSupport) {
  FrameGraph graph;
  int line = 0;
  graph.addPass<Handles>(
      "store_srgb",
      [&](Builder& b, Handles& h) {
        h.texture = b.create("srgb", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_SRGB, 8, 8));
        line = __LINE__ + 1;
        h.texture = b.write(h.texture, Access::StorageWriteCompute);
        b.sideEffect();
      },
      kNoExecute);
  expectError(graph,
              {"pass 'store_srgb'", "resource 'srgb'", here(line), "StorageWriteCompute is not supported"});
}

TEST(GraphErrors, SubresourceOutOfRange) {
  FrameGraph graph;
  int line = 0;
  graph.addPass<Handles>(
      "too_deep",
      [&](Builder& b, Handles& h) {
        h.texture = b.create("chain", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 16, 3));
        line = __LINE__ + 1;
        h.texture = b.write(h.texture, Access::StorageWriteCompute, Subresource::mip(3));
        b.sideEffect();
      },
      kNoExecute);
  expectError(graph, {"pass 'too_deep'", "resource 'chain'", here(line), "out of range", "3 mips"});
}

TEST(GraphErrors, AbsurdRangesDoNotWrapAround) {
  FrameGraph graph;
  graph.addPass<Handles>(
      "absurd",
      [&](Builder& b, Handles& h) {
        const auto desc = TextureDesc::cube(VK_FORMAT_R8G8B8A8_UNORM, 16, 2);
        (void)b.write(b.create("mips", desc), Access::StorageWriteCompute, {0xFFFFFFF0u, 0x20, 0, 6});
        h.texture =
            b.write(b.create("layers", desc), Access::StorageWriteCompute, {0, 1, 1, 0xFFFFFFFFu - 1});
        b.sideEffect();
      },
      kNoExecute);
  expectError(graph, {"2 frame graph errors", "resource 'mips'", "resource 'layers'", "out of range"});
}

TEST(GraphErrors, StaleHandleAfterAWrite) {
  FrameGraph graph;
  Texture first, second;
  graph.addPass<Handles>(
      "fill",
      [&](Builder& b, Handles&) {
        first = b.create("image", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 8));
        second = b.write(first, Access::StorageWriteCompute);
      },
      kNoExecute);
  int line = 0;
  graph.addPass<Handles>(
      "late",
      [&](Builder& b, Handles& h) {
        line = __LINE__ + 1;
        h.texture = b.write(first, Access::StorageWriteCompute);  // should use `second`
        b.sideEffect();
      },
      kNoExecute);
  expectError(graph, {"pass 'late'", "resource 'image'", here(line), "stale handle"});
}

TEST(GraphErrors, TwoLayoutsForOneSubresourceInOnePass) {
  FrameGraph graph;
  Texture image;
  graph.addPass<Handles>(
      "fill",
      [&](Builder& b, Handles&) {
        image = b.write(b.create("image", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 8)),
                        Access::StorageWriteCompute);
      },
      kNoExecute);
  graph.addPass<Handles>(
      "confused",
      [&](Builder& b, Handles& h) {
        (void)b.read(image, Access::SampledCompute);
        h.texture = b.write(image, Access::StorageWriteCompute);
        b.sideEffect();
      },
      kNoExecute);
  expectError(graph, {"pass 'confused'", "resource 'image'", "two layouts"});
}

TEST(GraphErrors, EveryErrorIsReportedAtOnce) {
  FrameGraph graph;
  graph.addPass<Handles>(
      "a",
      [&](Builder& b, Handles& h) {
        h.texture = b.create("x", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 0, 8));
        (void)b.read(Texture{}, Access::SampledCompute);
      },
      kNoExecute);
  expectError(graph, {"2 frame graph errors", "bad texture description", "invalid handle"});
}

TEST(GraphErrors, APassRefusesItsSettings) {
  FrameGraph graph;
  int line = 0;
  graph.addPass<Handles>(
      "capture",
      [&](Builder& b, Handles&) {
        line = __LINE__ + 1;
        b.fail("probe position is not finite");
      },
      kNoExecute);  // culled (no outputs), yet its error still fails the compile
  expectError(graph, {"1 frame graph error", "pass 'capture'", here(line), "probe position is not finite"});
}

TEST(AccessTable, CoversEveryAccess) {
  for (int i = 0; i < int(Access::Count); ++i) {
    const AccessInfo& info = accessInfo(Access(i));
    ASSERT_NE(info.name, nullptr) << "access " << i;
    EXPECT_NE(info.stage, 0u) << info.name;
    EXPECT_NE(info.access, 0u) << info.name;
    EXPECT_TRUE(info.forImages || info.forBuffers) << info.name;
    if (info.forImages) {
      EXPECT_NE(info.layout, VK_IMAGE_LAYOUT_UNDEFINED) << info.name;
      EXPECT_NE(info.imageUsage, 0u) << info.name;
      EXPECT_NE(info.formatFeature, 0u) << info.name;
    }
    if (info.forBuffers) {
      EXPECT_NE(info.bufferUsage, 0u) << info.name;
    }
    const bool writeBits =
        (info.access & (VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT)) !=
        0;
    EXPECT_EQ(info.writes, writeBits) << info.name << ": 'writes' must match its access mask";
  }
}

}  // namespace
}  // namespace prism::graph

namespace prism::graph {
namespace {

TEST(GraphErrors, MultisampleMisuse) {
  FrameGraph graph;
  struct Targets {
    Texture color, depth, resolved;
  };
  int mixedLine = 0, notAttachmentLine = 0, wrongTargetLine = 0;
  graph.addPass<Targets>(
      "draw",
      [&](Builder& b, Targets& t) {
        t.color = b.colorAttachment(
            b.create("msaa_color", TextureDesc::multisampled2D(VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8, 4)));
        mixedLine = __LINE__ + 1;
        t.depth = b.depthAttachment(b.create("depth", TextureDesc::image2D(VK_FORMAT_D32_SFLOAT, 8, 8)));
        const Texture loose = b.create("loose", TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8));
        notAttachmentLine = __LINE__ + 1;
        (void)b.resolveAttachment(
            loose, b.create("target_a", TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8)));
        wrongTargetLine = __LINE__ + 1;
        t.resolved = b.resolveAttachment(
            t.color, b.create("target_b", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 8)));
        b.sideEffect();
      },
      [](const Targets&, PassContext&) {});
  expectError(graph, {"pass 'draw'", "resource 'depth'", here(mixedLine),
                      "1 samples, but attachment 'msaa_color' has 4", here(notAttachmentLine),
                      "resolve source is not a colour attachment of this pass", "resource 'target_b'",
                      here(wrongTargetLine), "same format and size"});
}

TEST(GraphErrors, MultisampledCubeIsABadDescription) {
  FrameGraph graph;
  TextureDesc desc = TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, 8);
  desc.samples = 4;
  graph.create("cube", desc);
  TextureDesc three = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8);
  three.samples = 3;
  graph.create("three", three);
  expectError(graph, {"resource 'cube'", "multisampled texture is 2D with one mip and one layer",
                      "resource 'three'", "3 samples: expected a power of two"});
}

}  // namespace
}  // namespace prism::graph
