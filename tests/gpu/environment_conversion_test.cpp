// Environment sources into cubes and back, on lavapipe with validation: orientation
// against the CPU mappings, the cube mip chain against a CPU box filter, and the
// equirect -> cube -> equirect round trip's mean radiance.
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

#include "bake_outputs.hpp"
#include "cube_probe.hpp"
#include "gpu_fixture.hpp"
#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "math/cube_map.hpp"
#include "math/environment_mapping.hpp"
#include "math/mip_levels.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/image/cube_faces.hpp"
#include "prism/math/sh9.hpp"
#include "prism/passes/cube_to_environment.hpp"
#include "prism/passes/environment_to_cube.hpp"
#include "prism/passes/mipgen.hpp"

namespace prism {
namespace {

using graph::TextureDesc;
using passes::EnvironmentLayout;

// An environment image whose texels hold f(direction at the texel centre).
template <typename Radiance>
ImageRgba32f environmentImage(EnvironmentLayout layout, uint32_t width, uint32_t height, Radiance radiance) {
  ImageRgba32f image = ImageRgba32f::filled(width, height, 0, 0, 0, 1);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const glm::vec2 uv((x + 0.5f) / width, (y + 0.5f) / height);
      const glm::vec3 d = layout == EnvironmentLayout::Equirect ? math::directionFromEquirect(uv)
                                                                : math::directionFromSphereMap(uv);
      const glm::vec3 value = radiance(d);
      float* p = image.at(x, y);
      p[0] = value.x, p[1] = value.y, p[2] = value.z;
    }
  }
  return image;
}

class EnvironmentConversion : public test::GpuTest {
 protected:
  void SetUp() override {
    test::GpuTest::SetUp();
    auto toCube = passes::EnvironmentToCube::create(context());
    auto fromCube = passes::CubeToEnvironment::create(context());
    auto mips = passes::MipChain::create(context());
    ASSERT_TRUE(toCube.ok() && fromCube.ok() && mips.ok());
    toCube_ = std::make_unique<passes::EnvironmentToCube>(std::move(toCube).value());
    fromCube_ = std::make_unique<passes::CubeToEnvironment>(std::move(fromCube).value());
    mips_ = std::make_unique<passes::MipChain>(std::move(mips).value());
    resources_ = std::make_unique<graph::GraphResources>(context());
  }
  void TearDown() override {
    resources_.reset();
    toCube_.reset();
    fromCube_.reset();
    mips_.reset();
    test::GpuTest::TearDown();
  }

  void run(graph::FrameGraph& graph) {
    const Status compiled = graph.compile(*resources_);
    ASSERT_TRUE(compiled.ok()) << compiled.error().message;
    const Status executed = graph::executeOneShot(state(), graph, *resources_, "test.environment");
    ASSERT_TRUE(executed.ok()) << executed.error().message;
  }

  // source image (with mips) -> cube of `size` (with mips); returns the cube image.
  vk::Image toCube(const ImageRgba32f& source, EnvironmentLayout layout, uint32_t size) {
    const TextureDesc sourceDesc =
        TextureDesc::image2D(graph::kRadianceFormat, source.width, source.height,
                             TextureDesc::fullMipCount(std::max(source.width, source.height)));
    const TextureDesc cubeDesc =
        TextureDesc::cube(graph::kRadianceFormat, size, TextureDesc::fullMipCount(size));
    auto sourceImage = graph::createFloatTexture(state(), sourceDesc, {&source, 1}, "test.source");
    auto cubeImage = graph::createFloatTexture(state(), cubeDesc, {}, "test.cube");
    EXPECT_TRUE(sourceImage.ok() && cubeImage.ok());
    graph::FrameGraph graph;
    graph::Texture sourceTexture =
        graph.importTexture("source", graph::importRested(*sourceImage, sourceDesc));
    sourceTexture = mips_->add(graph, sourceTexture);
    graph::Texture cube = graph.importTexture("cube", graph::importRested(*cubeImage, cubeDesc));
    cube = toCube_->add(graph, sourceTexture, layout, cube);
    mips_->add(graph, cube);
    run(graph);
    return std::move(cubeImage).value();
  }

  std::unique_ptr<passes::EnvironmentToCube> toCube_;
  std::unique_ptr<passes::CubeToEnvironment> fromCube_;
  std::unique_ptr<passes::MipChain> mips_;
  std::unique_ptr<graph::GraphResources> resources_;
};

// Every cube texel must hold the direction it stands for, within a texel's angle.
void expectDirectionsMatch(vk::ContextState& state, const vk::Image& cube, uint32_t size, float minZ) {
  const float texelAngle = 2.0f / size;
  float worst = 0.0f;
  for (uint32_t face = 0; face < 6; ++face) {
    auto texels = graph::readFloatTexture(state, cube, 0, face);
    ASSERT_TRUE(texels.ok()) << texels.error().message;
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        const glm::vec3 expected = math::cubeTexelDirection(math::CubeFace(face), x, y, size);
        if (expected.z < minZ) continue;
        const float* p = texels->at(x, y);
        const glm::vec3 got = glm::normalize(glm::vec3(p[0], p[1], p[2]));
        const float angle = std::acos(std::clamp(glm::dot(got, expected), -1.0f, 1.0f));
        worst = std::max(worst, angle);
        ASSERT_LT(angle, texelAngle) << "face " << face << " texel " << x << "," << y;
      }
    }
  }
  std::cout << "[ prism    ] worst direction error " << worst / texelAngle << " texels\n";
}

TEST_F(EnvironmentConversion, EquirectToCubeMatchesTheCpuMapping) {
  const ImageRgba32f source =
      environmentImage(EnvironmentLayout::Equirect, 256, 128, [](const glm::vec3& d) { return d; });
  const vk::Image cube = toCube(source, EnvironmentLayout::Equirect, 32);
  expectDirectionsMatch(state(), cube, 32, -1.0f);
  // And through texture(samplerCube, d) at random directions.
  const auto directions = test::randomUnitDirections(1000, 5);
  auto samples = test::sampleCube(state(), cube, directions);
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  EXPECT_LT(test::worstDirectionError(directions, *samples), 2.0f / 32);
}

TEST_F(EnvironmentConversion, SphereMapToCubeMatchesTheCpuMapping) {
  const ImageRgba32f source =
      environmentImage(EnvironmentLayout::SphereMap, 256, 256, [](const glm::vec3& d) { return d; });
  const vk::Image cube = toCube(source, EnvironmentLayout::SphereMap, 32);
  // Behind the ball (towards -Z) the sphere map squeezes directions into its rim.
  expectDirectionsMatch(state(), cube, 32, -0.8f);
  std::vector<glm::vec3> directions;
  for (const glm::vec3& d : test::randomUnitDirections(1200, 6)) {
    if (d.z >= -0.8f) directions.push_back(d);
  }
  auto samples = test::sampleCube(state(), cube, directions);
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  EXPECT_LT(test::worstDirectionError(directions, *samples), 2.0f / 32);
}

TEST_F(EnvironmentConversion, ANonSquareSphereMapFailsTheCompile) {
  const TextureDesc sourceDesc = TextureDesc::image2D(graph::kRadianceFormat, 32, 16);
  const TextureDesc cubeDesc = TextureDesc::cube(graph::kRadianceFormat, 8);
  auto sourceImage = graph::createFloatTexture(state(), sourceDesc, {}, "test.source");
  auto cubeImage = graph::createFloatTexture(state(), cubeDesc, {}, "test.cube");
  ASSERT_TRUE(sourceImage.ok() && cubeImage.ok());
  graph::FrameGraph graph;
  toCube_->add(graph, graph.importTexture("source", graph::importRested(*sourceImage, sourceDesc)),
               EnvironmentLayout::SphereMap,
               graph.importTexture("cube", graph::importRested(*cubeImage, cubeDesc)));
  const Status compiled = graph.compile(*resources_);
  ASSERT_FALSE(compiled.ok());
  EXPECT_NE(compiled.error().message.find("pass 'environment_to_cube'"), std::string::npos)
      << compiled.error().message;
  EXPECT_NE(compiled.error().message.find("a sphere map must be square, this one is 32x16"),
            std::string::npos)
      << compiled.error().message;
}

TEST_F(EnvironmentConversion, SixFacesUploadAsTheCubeTheSamplerSees) {
  constexpr uint32_t kSize = 16;
  std::array<ImageRgba32f, 6> faces;
  for (uint32_t face = 0; face < 6; ++face) {
    faces[face] = ImageRgba32f::filled(kSize, kSize, 0, 0, 0, 1);
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const glm::vec3 d = math::cubeTexelDirection(math::CubeFace(face), x, y, kSize);
        float* p = faces[face].at(x, y);
        p[0] = d.x, p[1] = d.y, p[2] = d.z;
      }
    }
  }
  auto cube = cubeFromFaces(faces, {"px", "nx", "py", "ny", "pz", "nz"});
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  auto image = graph::createFloatTexture(state(), TextureDesc::cube(graph::kRadianceFormat, kSize),
                                           cube->faces, "test.face_cube");
  ASSERT_TRUE(image.ok()) << image.error().message;
  const auto directions = test::randomUnitDirections(1000, 8);
  auto samples = test::sampleCube(state(), *image, directions);
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  EXPECT_LT(test::worstDirectionError(directions, *samples), 2.0f / kSize);
}

TEST_F(EnvironmentConversion, CubeToSphereMapMatchesTheCpuMapping) {
  const ImageRgba32f source =
      environmentImage(EnvironmentLayout::Equirect, 256, 128, [](const glm::vec3& d) { return d; });
  const vk::Image cube = toCube(source, EnvironmentLayout::Equirect, 32);
  constexpr uint32_t kSize = 64;
  const TextureDesc cubeDesc =
      TextureDesc::cube(graph::kRadianceFormat, 32, TextureDesc::fullMipCount(32));
  const TextureDesc sphereDesc = TextureDesc::image2D(graph::kRadianceFormat, kSize, kSize);
  auto sphereImage = graph::createFloatTexture(state(), sphereDesc, {}, "test.sphere");
  ASSERT_TRUE(sphereImage.ok());
  graph::FrameGraph graph;
  fromCube_->add(graph, graph.importTexture("cube", graph::importRested(cube, cubeDesc)),
                 EnvironmentLayout::SphereMap,
                 graph.importTexture("sphere", graph::importRested(*sphereImage, sphereDesc)));
  run(graph);
  auto sphere = graph::readFloatTexture(state(), *sphereImage, 0, 0);
  ASSERT_TRUE(sphere.ok());
  uint32_t inside = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec2 uv((x + 0.5f) / kSize, (y + 0.5f) / kSize);
      const float* p = sphere->at(x, y);
      if (glm::length(2.0f * uv - 1.0f) > 1.0f) {
        ASSERT_EQ(p[3], 0.0f) << "outside the ball is transparent";
        continue;
      }
      const glm::vec3 expected = math::directionFromSphereMap(uv);
      if (expected.z < -0.8f) continue;  // the rim squeezes many directions into a pixel
      ++inside;
      const glm::vec3 got = glm::normalize(glm::vec3(p[0], p[1], p[2]));
      ASSERT_LT(std::acos(std::clamp(glm::dot(got, expected), -1.0f, 1.0f)), 2.0f / 32) << x << "," << y;
    }
  }
  EXPECT_GT(inside, 2000u);
}

TEST_F(EnvironmentConversion, CubeMipChainIsTheSolidAngleWeightedBoxFilter) {
  const ImageRgba32f source = environmentImage(EnvironmentLayout::Equirect, 128, 64, [](const glm::vec3& d) {
    return glm::vec3(1.0f + d.x, 2.0f + d.y * d.y, 0.5f + 0.5f * d.z);
  });
  const vk::Image cube = toCube(source, EnvironmentLayout::Equirect, 16);
  for (uint32_t face = 0; face < 6; ++face) {
    auto mip0 = graph::readFloatTexture(state(), cube, 0, face);
    auto mip1 = graph::readFloatTexture(state(), cube, 1, face);
    ASSERT_TRUE(mip0.ok() && mip1.ok());
    for (uint32_t y = 0; y < 8; ++y) {
      for (uint32_t x = 0; x < 8; ++x) {
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0, weights = 0.0;
          for (uint32_t j = 2 * y; j < 2 * y + 2; ++j) {
            for (uint32_t i = 2 * x; i < 2 * x + 2; ++i) {
              sum += mip0->at(i, j)[c] * math::cubeTexelSolidAngle(i, j, 16);
              weights += math::cubeTexelSolidAngle(i, j, 16);
            }
          }
          EXPECT_NEAR(weights, math::cubeTexelSolidAngle(x, y, 8), 1e-9);
          ASSERT_NEAR(mip1->at(x, y)[c], sum / weights, 2e-5 * std::abs(sum / weights)) << face << " " << x << "," << y;
        }
      }
    }
  }
}

TEST_F(EnvironmentConversion, EquirectRoundTripKeepsMeanRadiance) {
  // A smooth HDR sky: brighter overhead, a soft warm glow, a darker ground.
  const glm::vec3 glow = glm::normalize(glm::vec3(0.4f, 0.5f, -0.6f));
  auto sky = [&](const glm::vec3& d) {
    const float overhead = std::max(0.0f, d.y);
    const float soft = std::exp(-6.0f * (1.0f - glm::dot(d, glow)));
    return glm::vec3(0.2f + 1.5f * overhead * overhead + 6.0f * soft, 0.3f + 1.2f * overhead + 3.0f * soft,
                     0.5f + 2.0f * overhead + 0.5f * soft);
  };
  constexpr uint32_t kWidth = 256, kHeight = 128;
  const ImageRgba32f source = environmentImage(EnvironmentLayout::Equirect, kWidth, kHeight, sky);
  const vk::Image cube = toCube(source, EnvironmentLayout::Equirect, 64);

  const TextureDesc cubeDesc =
      TextureDesc::cube(graph::kRadianceFormat, 64, TextureDesc::fullMipCount(64));
  const TextureDesc backDesc = TextureDesc::image2D(graph::kRadianceFormat, kWidth, kHeight);
  auto backImage = graph::createFloatTexture(state(), backDesc, {}, "test.back");
  ASSERT_TRUE(backImage.ok());
  graph::FrameGraph graph;
  const graph::Texture cubeTexture = graph.importTexture("cube", graph::importRested(cube, cubeDesc));
  fromCube_->add(graph, cubeTexture, EnvironmentLayout::Equirect,
                 graph.importTexture("back", graph::importRested(*backImage, backDesc)));
  run(graph);
  auto back = graph::readFloatTexture(state(), *backImage, 0, 0);
  ASSERT_TRUE(back.ok());

  // Solid-angle-weighted mean (equirect rows weigh sin(theta)).
  glm::dvec3 before(0.0), after(0.0);
  double weight = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    const double w = std::sin((y + 0.5) / kHeight * glm::pi<double>());
    for (uint32_t x = 0; x < kWidth; ++x) {
      before += w * glm::dvec3(source.at(x, y)[0], source.at(x, y)[1], source.at(x, y)[2]);
      after += w * glm::dvec3(back->at(x, y)[0], back->at(x, y)[1], back->at(x, y)[2]);
      weight += w;
    }
  }
  before /= weight;
  after /= weight;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(after[c] / before[c], 1.0, 0.005)
        << "channel " << c << ": " << after[c] << " vs " << before[c];
  }
  std::cout << "[ prism    ] mean radiance ratio " << after.x / before.x << " " << after.y / before.y << " "
            << after.z / before.z << "\n";
}


// An equirect pixel's exact solid angle.
double equirectPixelSolidAngle(uint32_t y, uint32_t width, uint32_t height) {
  const double pi = glm::pi<double>();
  return 2.0 * pi / width * (std::cos(pi * y / height) - std::cos(pi * (y + 1) / height));
}

// The brute force: each source pixel projected at its centre, weighted by its solid angle.
math::Sh9 projectEquirect(const ImageRgba32f& image) {
  math::Sh9 sh;
  for (uint32_t y = 0; y < image.height; ++y) {
    const double omega = equirectPixelSolidAngle(y, image.width, image.height);
    for (uint32_t x = 0; x < image.width; ++x) {
      const glm::dvec3 d = math::directionFromEquirect({(x + 0.5f) / image.width, (y + 0.5f) / image.height});
      const auto basis = math::shBasis(d);
      const float* p = image.at(x, y);
      for (int i = 0; i < 9; ++i) sh.coefficients[i] += glm::dvec3(p[0], p[1], p[2]) * basis[i] * omega;
    }
  }
  return sh;
}

TEST_F(EnvironmentConversion, EquirectToCubeKeepsASmallSunsEnergyAtEverySize) {
  // A smooth daylight sky with a sun 30,000x its mean: 12 source pixels, then single
  // pixels (at a pole row, on the wrap seam, mid-sky). Before exact overlap a 256 cube
  // lost 0.9% of the 12-pixel sun's energy (1.2% at 128) and SH9 irradiance was 3.4% off.
  constexpr uint32_t kWidth = 1024, kHeight = 512;
  const ImageRgba32f sky = environmentImage(EnvironmentLayout::Equirect, kWidth, kHeight, [](const glm::vec3& d) {
    return glm::vec3(0.3f + 0.7f * std::max(d.y, 0.0f), 0.4f + 0.6f * std::max(d.y, 0.0f), 0.6f);
  });
  struct Sun {
    uint32_t x, y, width, height;
  };
  const Sun suns[] = {{700, 150, 4, 3}, {300, 0, 1, 1}, {0, 200, 1, 1}, {517, 333, 1, 1}, {1023, 511, 1, 1}};
  for (const Sun& sun : suns) {
    ImageRgba32f source = sky;
    for (uint32_t y = sun.y; y < sun.y + sun.height; ++y) {
      for (uint32_t x = sun.x; x < sun.x + sun.width; ++x) {
        for (int c = 0; c < 3; ++c) source.at(x, y)[c] = 30000.0f * 0.6f;
      }
    }
    double expected = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y) {
      for (uint32_t x = 0; x < kWidth; ++x) expected += source.at(x, y)[1] * equirectPixelSolidAngle(y, kWidth, kHeight);
    }
    const math::Sh9 reference = projectEquirect(source);
    for (const uint32_t size : sun.width > 1 ? std::vector<uint32_t>{64, 128, 256, 512} : std::vector<uint32_t>{64, 128}) {
      const vk::Image cubeImage = toCube(source, EnvironmentLayout::Equirect, size);
      for (uint32_t mip = 0; mip <= math::fullMipCount(size) - 1; ++mip) {
        auto read = graph::readFloatCube(state(), cubeImage, mip);
        ASSERT_TRUE(read.ok()) << read.error().message;
        const CubeRgba32f& cube = *read;
        const double ratio = test::cubeIntegral(cube) / expected;
        EXPECT_NEAR(ratio, 1.0, 0.002) << "sun at " << sun.x << "," << sun.y << ", cube " << size << " mip " << mip;
        if (mip > 0) continue;
        const math::Sh9 got = math::projectCube(cube);
        double worst = 0.0, mean = 0.0;
        const auto normals = test::randomUnitDirections(200, 11);
        for (const glm::vec3& n : normals) mean += math::shIrradiance(reference, n).y / normals.size();
        for (const glm::vec3& n : normals) {
          worst = std::max(worst, std::abs(math::shIrradiance(got, n).y - math::shIrradiance(reference, n).y));
        }
        EXPECT_LT(worst / mean, 0.005) << "SH9 irradiance, sun at " << sun.x << "," << sun.y << ", cube " << size;
        if (sun.width > 1)
          std::cout << "[ prism    ] cube " << size << ": integral " << ratio << ", SH9 irradiance off by "
                    << worst / mean << " of the mean\n";
      }
    }
  }
}

}  // namespace
}  // namespace prism
