// The DOT export names passes and resource versions, greys out culled nodes and puts
// the planned barriers on edges. Writes test-output/frame_graph.dot (the README's
// picture is this file rendered by graphviz).
#include <gtest/gtest.h>

#include <fstream>

#include "image_diff.hpp"
#include "mock_graph_device.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

struct Handles {
  Texture texture;
};
constexpr auto kNoExecute = [](const Handles&, PassContext&) {};

TEST(GraphDot, ShowsPassesVersionsCulledNodesAndBarriers) {
  FrameGraph graph;
  const Texture mip0 =
      graph
          .addPass<Handles>(
              "capture",
              [](Builder& b, Handles& h) {
                h.texture = b.create("environment", TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, 64, 3));
                h.texture = b.colorAttachment(h.texture, {AttachmentLoad::Clear}, {0, 1, 0, 6});
              },
              kNoExecute)
          .texture;
  Texture chain = mip0;
  for (uint32_t mip = 1; mip < 3; ++mip) {
    chain = graph
                .addPass<Handles>(
                    "mip" + std::to_string(mip),
                    [&](Builder& b, Handles& h) {
                      h.texture = b.read(chain, Access::SampledCompute, Subresource::mip(mip - 1));
                      h.texture = b.write(h.texture, Access::StorageWriteCompute, Subresource::mip(mip));
                    },
                    kNoExecute)
                .texture;
  }
  graph.addPass<Handles>(
      "debug_view",
      [&](Builder& b, Handles& h) {
        (void)b.read(chain, Access::SampledFragment);
        h.texture = b.colorAttachment(
            b.create("debug_image", TextureDesc::image2D(VK_FORMAT_R8G8B8A8_UNORM, 64, 64)));
      },
      kNoExecute);  // nobody reads debug_image: culled
  graph.addPass<Handles>(
      "shade",
      [&](Builder& b, Handles&) {
        (void)b.read(chain, Access::SampledFragment);
        b.sideEffect();
      },
      kNoExecute);
  test::MockGraphDevice device;
  ASSERT_TRUE(graph.compile(device).ok());
  const std::string dot = graph.toDot();
  std::ofstream(test::testOutputDir() + "/frame_graph.dot") << dot;

  EXPECT_EQ(dot.rfind("digraph frame_graph {", 0), 0u);
  EXPECT_NE(dot.find("label=\"capture\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"environment v3\""), std::string::npos) << "three writes, three versions";
  EXPECT_NE(dot.find("label=\"debug_view\", fillcolor=\"#dddddd\""), std::string::npos)
      << "culled pass is grey";
  EXPECT_NE(dot.find("GENERAL -> SHADER_READ_ONLY (mip 1+1)"), std::string::npos)
      << "barrier on the mip2 edge";
  EXPECT_NE(dot.find("UNDEFINED -> COLOR_ATTACHMENT"), std::string::npos);
}

}  // namespace
}  // namespace prism::graph
