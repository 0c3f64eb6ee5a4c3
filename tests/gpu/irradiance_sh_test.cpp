// SH9 projection on the GPU against the CPU quadrature (math/sh9.hpp), on a random HDR
// cube and on the white furnace.
#include <cstring>
#include <random>

#include <glm/gtc/packing.hpp>

#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "passes/irradiance_sh.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/math/sh9.hpp"

namespace prism {
namespace {

class IrradianceShTest : public test::GpuTest {
 protected:
  // Projects `cube` on the GPU; returns 9 RGB coefficients.
  std::array<glm::dvec3, 9> project(const CubeRgba32f& cube) {
    auto pass = passes::IrradianceSh::create(state());
    EXPECT_TRUE(pass.ok());
    const graph::TextureDesc desc = graph::TextureDesc::cube(graph::kRadianceFormat, cube.size);
    auto image = graph::createFloatTexture(state(), desc, cube.faces, "test.sh_cube");
    auto readback = vk::createBuffer(state(),
                                     {passes::IrradianceSh::kCoefficientBytes,
                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::Readback},
                                     "test.sh_coefficients");
    EXPECT_TRUE(image.ok() && readback.ok());
    graph::GraphResources resources(context());
    graph::FrameGraph graph;
    graph::ImportedBuffer host;
    host.buffer = readback->get();
    host.desc = {passes::IrradianceSh::kCoefficientBytes};
    host.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    host.hasExit = true;
    host.exit = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    pass->add(graph, graph.importTexture("cube", graph::importRested(*image, desc)),
              graph.importBuffer("sh", host));
    const Status compiled = graph.compile(resources);
    EXPECT_TRUE(compiled.ok()) << compiled.error().message;
    const Status executed = graph::executeOneShot(state(), graph, resources, "test.sh9");
    EXPECT_TRUE(executed.ok()) << executed.error().message;
    float raw[36];
    std::memcpy(raw, readback->mapped(), sizeof(raw));
    std::array<glm::dvec3, 9> result;
    for (int i = 0; i < 9; ++i) result[i] = {raw[4 * i], raw[4 * i + 1], raw[4 * i + 2]};
    return result;
  }
};

TEST_F(IrradianceShTest, MatchesTheCpuQuadratureOnARandomHdrCube) {
  constexpr uint32_t kSize = 32;
  std::mt19937 random(99);
  std::exponential_distribution<float> hdr(0.5f);  // mostly dim, some texels very bright
  CubeRgba32f cube;
  cube.size = kSize;
  for (ImageRgba32f& face : cube.faces) {
    face = ImageRgba32f::filled(kSize, kSize, 0, 0, 0, 1);
    for (size_t i = 0; i < face.pixels.size(); ++i) {
      if (i % 4 != 3) face.pixels[i] = hdr(random);
    }
  }
  const std::array<glm::dvec3, 9> gpu = project(cube);
  // The reference sees the texels the GPU sees: rounded to half.
  CubeRgba32f rounded = cube;
  for (ImageRgba32f& face : rounded.faces) {
    for (float& value : face.pixels) value = glm::unpackHalf1x16(glm::packHalf1x16(value));
  }
  const math::Sh9 cpu = math::projectCube(rounded);
  double largest = 0.0;
  for (const glm::dvec3& c : cpu.coefficients)
    largest = std::max({largest, std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  for (int i = 0; i < 9; ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(gpu[i][c], cpu.coefficients[i][c], 1e-4 * largest)
          << "coefficient " << i << " channel " << c;
    }
  }
}

TEST_F(IrradianceShTest, WhiteFurnaceGivesTwoRootPi) {
  CubeRgba32f cube;
  cube.size = 16;
  for (ImageRgba32f& face : cube.faces) face = ImageRgba32f::filled(16, 16, 1, 1, 1, 1);
  const std::array<glm::dvec3, 9> gpu = project(cube);
  EXPECT_NEAR(gpu[0].x, 2.0 * std::sqrt(3.14159265358979), 1e-4);
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(gpu[i].x, 0.0, 1e-5) << i;
}

}  // namespace
}  // namespace prism
