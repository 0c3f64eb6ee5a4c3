// The tonemap pass against its CPU references (math/tonemap.hpp): every operator over a
// ramp of radiance from 0 to ~60, at two exposures, into 8-bit sRGB (within one step)
// and, with no operator, into RGBA16F (radiance x 2^EV within half precision).

#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/passes/tonemap.hpp"
#include "vk/formats.hpp"

namespace prism {
namespace {

class TonemapTest : public test::GpuTest {};

constexpr uint32_t kWidth = 64, kHeight = 4;

ImageRgba32f ramp() {
  ImageRgba32f image = ImageRgba32f::filled(kWidth, kHeight, 0, 0, 0, 1);
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const float t = float(x) / float(kWidth - 1);
      float* p = image.at(x, y);
      p[0] = 60.0f * t * t * t;
      p[1] = 0.5f * p[0] * float(y + 1) / kHeight;
      p[2] = 4.0f * t;
    }
  }
  return image;
}

TEST_F(TonemapTest, EveryOperatorMatchesItsCpuReference) {
  auto pass = passes::TonemapPass::create(context());
  ASSERT_TRUE(pass.ok()) << pass.error().message;
  const ImageRgba32f input = ramp();
  const auto inputDesc = graph::TextureDesc::image2D(graph::kRadianceFormat, kWidth, kHeight);
  auto source = graph::createFloatTexture(state(), inputDesc, {&input, 1}, "test.hdr");
  ASSERT_TRUE(source.ok());

  for (const math::Tonemap mapping :
       {math::Tonemap::None, math::Tonemap::Aces, math::Tonemap::Reinhard, math::Tonemap::Neutral}) {
    for (const float exposure : {0.0f, -2.5f}) {
      const bool linear = mapping == math::Tonemap::None;
      vk::ImageDesc desc;
      desc.format = linear ? passes::TonemapPass::kLinearFormat : passes::TonemapPass::kDisplayFormat;
      desc.extent = {kWidth, kHeight, 1};
      desc.usage =
          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
      auto output = vk::createImage(state(), desc, "test.output");
      ASSERT_TRUE(output.ok());
      graph::ImportedTexture imported;
      imported.image = output->get();
      imported.desc = graph::TextureDesc::image2D(desc.format, kWidth, kHeight);
      imported.usage = desc.usage;
      imported.hasExit = true;
      imported.exit = {graph::kSampledRest.layout, graph::kSampledRest.stage, graph::kSampledRest.access};

      graph::GraphResources resources(context());
      graph::FrameGraph graph;
      pass->add(graph, graph.importTexture("hdr", graph::importRested(*source, inputDesc)),
                graph.importTexture("output", imported), {exposure, mapping});
      ASSERT_TRUE(graph.compile(resources).ok());
      ASSERT_TRUE(graph::executeOneShot(state(), graph, resources, "tonemap test").ok());
      auto bytes = vk::readImage(state(), *output, 0, 0, graph::kSampledRest);
      ASSERT_TRUE(bytes.ok());

      float worst = 0.0f;
      for (uint32_t i = 0; i < kWidth * kHeight; ++i) {
        const float* in = &input.pixels[i * 4];
        const glm::vec3 expected = math::tonemap(mapping, glm::vec3(in[0], in[1], in[2]) * std::exp2(exposure));
        for (int c = 0; c < 3; ++c) {
          float actual;
          float error;
          if (linear) {
            std::memcpy(&actual, bytes->data() + (i * 4 + c) * sizeof(float), sizeof(float));
            error = std::abs(actual - expected[c]) / std::max(1.0f, expected[c]);
          } else {
            actual = float(uint8_t((*bytes)[i * 4 + c])) / 255.0f;
            error = std::abs(actual - linearToSrgb(expected[c])) * 255.0f;  // in 8-bit steps
          }
          worst = std::max(worst, error);
        }
      }
      if (linear) {
        EXPECT_LT(worst, 1e-5f) << "relative error (float32 output), exposure " << exposure;
      } else {
        EXPECT_LE(worst, 1.01f) << "8-bit steps, operator " << int(mapping) << ", exposure " << exposure;
      }
    }
  }
}

// Issue 30: a host's swapchain formats. 0.18 (no operator) reads back as 118 from both the
// hardware sRGB encode (SRGB formats) and the shader's (UNORM ones), 472 of 1023 from
// 10-bit UNORM, and 0.18 from the float formats within their precision.
TEST_F(TonemapTest, EveryHostFormatIsWrittenAndReadsBackAsItShould) {
  auto pass = passes::TonemapPass::create(context());
  ASSERT_TRUE(pass.ok()) << pass.error().message;
  const ImageRgba32f grey = ImageRgba32f::filled(8, 4, 0.18f, 0.18f, 0.18f);
  const auto inputDesc = graph::TextureDesc::image2D(graph::kRadianceFormat, 8, 4);
  auto source = graph::createFloatTexture(state(), inputDesc, {&grey, 1}, "test.grey");
  ASSERT_TRUE(source.ok());
  for (const VkFormat format :
       {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM,
        VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_B10G11R11_UFLOAT_PACK32,
        VK_FORMAT_R32G32B32A32_SFLOAT}) {
    vk::ImageDesc desc;
    desc.format = format;
    desc.extent = {8, 4, 1};
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    auto output = vk::createImage(state(), desc, "test.host_output");
    ASSERT_TRUE(output.ok()) << output.error().message;
    graph::ImportedTexture imported;
    imported.image = output->get();
    imported.desc = graph::TextureDesc::image2D(format, 8, 4);
    imported.usage = desc.usage;
    imported.hasExit = true;  // as a host reading its frame back
    const ResourceState readable{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                 VK_ACCESS_2_TRANSFER_READ_BIT};
    imported.exit = readable;
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    pass->add(graph, graph.importTexture("hdr", graph::importRested(*source, inputDesc)),
              graph.importTexture("output", imported), {0.0f, math::Tonemap::None});
    const Status compiled = graph.compile(resources);
    ASSERT_TRUE(compiled.ok()) << compiled.error().message;
    ASSERT_TRUE(graph::executeOneShot(state(), graph, resources, "tonemap host formats").ok());
    auto bytes = vk::readImage(state(), *output, 0, 0, readable);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    const uint8_t* texel = reinterpret_cast<const uint8_t*>(bytes->data()) + 4 * (8 + 3);  // a texel inside
    uint32_t packed = 0;
    std::memcpy(&packed, texel, 4);
    switch (format) {
      case VK_FORMAT_R8G8B8A8_SRGB:
      case VK_FORMAT_B8G8R8A8_SRGB:
      case VK_FORMAT_R8G8B8A8_UNORM:
      case VK_FORMAT_B8G8R8A8_UNORM:
        for (int c = 0; c < 3; ++c)
          EXPECT_EQ(int(texel[c]), 118) << vk::formatName(format) << " channel " << c;
        EXPECT_EQ(int(texel[3]), 255) << vk::formatName(format);
        break;
      case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(int((packed >> (10 * c)) & 1023u), 472, 1) << "channel " << c;
        break;
      case VK_FORMAT_R16G16B16A16_SFLOAT: {
        const auto* rgba = reinterpret_cast<const uint16_t*>(bytes->data()) + 4 * (8 + 3);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(glm::unpackHalf1x16(rgba[c]), 0.18f, 2e-4f) << "channel " << c;
        break;
      }
      case VK_FORMAT_B10G11R11_UFLOAT_PACK32: {
        const glm::vec3 rgb = glm::unpackF2x11_1x10(packed);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], 0.18f, 0.18f / 16.0f) << "channel " << c;
        break;
      }
      default: {
        const auto* rgba = reinterpret_cast<const float*>(bytes->data()) + 4 * (8 + 3);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(rgba[c], 0.18f) << "channel " << c;
      }
    }
  }
}

TEST_F(TonemapTest, AbsurdExposureFailsTheCompileNamingThePass) {
  auto pass = passes::TonemapPass::create(context());
  ASSERT_TRUE(pass.ok());
  graph::FrameGraph graph;
  const graph::Texture hdr =
      graph.create("hdr", graph::TextureDesc::image2D(graph::kRadianceFormat, 8, 8));
  const graph::Texture out = graph.create("out", graph::TextureDesc::image2D(VK_FORMAT_R8_UNORM, 8, 4));
  pass->add(graph, hdr, out, {std::nanf(""), math::Tonemap::Aces});
  graph::GraphResources resources(context());
  const Status compiled = graph.compile(resources);
  ASSERT_FALSE(compiled.ok());
  EXPECT_NE(compiled.error().message.find("pass 'tonemap'"), std::string::npos) << compiled.error().message;
  EXPECT_NE(compiled.error().message.find("exposure"), std::string::npos) << compiled.error().message;
  // The format by name, and what is accepted, truthfully (it once listed RGBA16F, refused too).
  EXPECT_NE(
      compiled.error().message.find(
          "output format R8_UNORM: expected R8G8B8A8_SRGB, B8G8R8A8_SRGB, R8G8B8A8_UNORM, B8G8R8A8_UNORM, "
          "A2B10G10R10_UNORM_PACK32, R16G16B16A16_SFLOAT, B10G11R11_UFLOAT_PACK32 or R32G32B32A32_SFLOAT"),
      std::string::npos)
      << compiled.error().message;
  EXPECT_NE(compiled.error().message.find("size"), std::string::npos) << compiled.error().message;
}

}  // namespace
}  // namespace prism
