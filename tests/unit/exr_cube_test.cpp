// OpenEXR cube environment maps: exact round trips, OpenEXR's own directions agree with
// Prism's cube convention, other tools see the envmap attribute, bad files are errors.
#include <gtest/gtest.h>

#include <ImfEnvmap.h>
#include <glm/geometric.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image_diff.hpp"
#include "math/cube_map.hpp"
#include "prism/image.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

class ExrCube : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::testOutputDir()) / "exr_cube" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

// Every texel distinct and exactly representable in half: (face, x, y, index).
CubeRgba32f numberedCube(uint32_t size) {
  CubeRgba32f cube;
  cube.size = size;
  for (uint32_t face = 0; face < 6; ++face) {
    cube.faces[face] = ImageRgba32f::filled(size, size, 0, 0, 0, 0);
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        float* p = cube.faces[face].at(x, y);
        p[0] = float(face);
        p[1] = float(x);
        p[2] = float(y);
        p[3] = float(face * size * size + y * size + x);
      }
    }
  }
  return cube;
}

void expectSameCube(const CubeRgba32f& a, const CubeRgba32f& b) {
  ASSERT_EQ(a.size, b.size);
  for (int face = 0; face < 6; ++face) EXPECT_EQ(a.faces[face].pixels, b.faces[face].pixels) << "face " << face;
}

TEST_F(ExrCube, FloatAndHalfRoundTripsAreExact) {
  const CubeRgba32f cube = numberedCube(8);
  for (const ExrPixelType type : {ExrPixelType::Float, ExrPixelType::Half}) {
    const fs::path path = dir_ / (type == ExrPixelType::Float ? "float.exr" : "half.exr");
    ASSERT_TRUE(writeExrCube(path, cube, type).ok());
    const auto loaded = loadExrCube(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    expectSameCube(*loaded, cube);
  }
}

TEST_F(ExrCube, OpenExrDirectionsAgreeWithPrismsCube) {
  // Store each texel's own Prism direction, then read the strip as a plain image and ask
  // OpenEXR which direction each of its pixels means.
  constexpr uint32_t kSize = 16;
  CubeRgba32f cube;
  cube.size = kSize;
  for (uint32_t face = 0; face < 6; ++face) {
    cube.faces[face] = ImageRgba32f::filled(kSize, kSize, 0, 0, 0, 1);
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const glm::vec3 d = math::cubeTexelDirection(math::CubeFace(face), x, y, kSize);
        float* p = cube.faces[face].at(x, y);
        p[0] = d.x, p[1] = d.y, p[2] = d.z;
      }
    }
  }
  const fs::path path = dir_ / "directions.exr";
  ASSERT_TRUE(writeExrCube(path, cube, ExrPixelType::Float).ok());
  const auto strip = loadImage(path);
  ASSERT_TRUE(strip.ok()) << strip.error().message;
  ASSERT_EQ(strip->width, kSize);
  ASSERT_EQ(strip->height, 6 * kSize);

  const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(kSize - 1, 6 * kSize - 1));
  const float texelAngle = 2.0f / kSize;  // about one texel at the face centre, in radians
  for (int face = 0; face < 6; ++face) {
    for (uint32_t py = 0; py < kSize; ++py) {
      for (uint32_t px = 0; px < kSize; ++px) {
        const Imath::V2f pif{float(px), float(py)};
        const Imath::V2f at = Imf::CubeMap::pixelPosition(Imf::CubeMapFace(face), window, pif);
        const Imath::V3f expected = Imf::CubeMap::direction(Imf::CubeMapFace(face), window, pif).normalized();
        const float* stored = strip->at(uint32_t(at.x), uint32_t(at.y));
        const float cosine = glm::dot(glm::vec3(stored[0], stored[1], stored[2]),
                                      glm::vec3(expected.x, expected.y, expected.z));
        ASSERT_GT(cosine, std::cos(texelAngle)) << "face " << face << " pixel " << px << "," << py;
      }
    }
  }
}

TEST_F(ExrCube, OiiotoolSeesTheCubeEnvmap) {
  const fs::path path = dir_ / "for_oiiotool.exr";
  ASSERT_TRUE(writeExrCube(path, numberedCube(4)).ok());
  const std::string command = "oiiotool --info -v '" + path.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  ASSERT_EQ(pclose(pipe), 0) << output;
  EXPECT_NE(output.find("4 x   24"), std::string::npos) << output;
  EXPECT_NE(output.find("textureformat: \"CubeFace Environment\""), std::string::npos) << output;
}

TEST_F(ExrCube, BadInputsAreErrorsNamingTheFile) {
  const fs::path plain = dir_ / "plain.exr";
  ASSERT_TRUE(writeExr(plain, ImageRgba32f::filled(4, 24, 1, 1, 1)).ok());
  auto loaded = loadExrCube(plain);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(plain.string()), std::string::npos);
  EXPECT_NE(loaded.error().message.find("not a cube environment map"), std::string::npos) << loaded.error().message;

  const fs::path whole = dir_ / "whole.exr";
  ASSERT_TRUE(writeExrCube(whole, numberedCube(32), ExrPixelType::Float).ok());
  const fs::path truncated = dir_ / "truncated.exr";
  fs::copy_file(whole, truncated);
  fs::resize_file(truncated, fs::file_size(whole) / 2);
  loaded = loadExrCube(truncated);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(truncated.string()), std::string::npos) << loaded.error().message;

  const fs::path text = dir_ / "notes.exr";
  std::ofstream(text) << "not an EXR";
  loaded = loadExrCube(text);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(text.string()), std::string::npos);

  EXPECT_FALSE(loadExrCube(dir_ / "missing.exr").ok());
}

TEST_F(ExrCube, MismatchedFacesAreRefusedAndNothingIsWritten) {
  CubeRgba32f cube = numberedCube(8);
  cube.faces[3] = ImageRgba32f::filled(8, 4, 0, 0, 0);
  const fs::path path = dir_ / "bad.exr";
  const Status status = writeExrCube(path, cube);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("face 3 is 8x4"), std::string::npos) << status.error().message;
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace prism

#include "prism/image/cube_faces.hpp"

namespace prism {
namespace {

TEST_F(ExrCube, SixFaceFilesMakeACubeWithSizesChecked) {
  std::array<std::filesystem::path, 6> paths;
  for (int face = 0; face < 6; ++face) {
    paths[face] = dir_ / ("face" + std::to_string(face) + ".png");
    ASSERT_TRUE(writePng(paths[face], ImageRgba32f::filled(8, 8, face / 5.0f, 0.5f, 0.25f)).ok());
  }
  auto cube = loadCubeFaces(paths);
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  EXPECT_EQ(cube->size, 8u);
  EXPECT_NEAR(linearToSrgb(cube->faces[5].at(3, 3)[0]), 1.0f, 1.0f / 255);

  ASSERT_TRUE(writePng(paths[3], ImageRgba32f::filled(4, 4, 1, 1, 1)).ok());
  cube = loadCubeFaces(paths);
  ASSERT_FALSE(cube.ok());
  EXPECT_NE(cube.error().message.find(paths[3].string() + " (-Y face): is 4x4"), std::string::npos)
      << cube.error().message;

  ASSERT_TRUE(writePng(paths[3], ImageRgba32f::filled(8, 4, 1, 1, 1)).ok());
  cube = loadCubeFaces(paths);
  ASSERT_FALSE(cube.ok());
  EXPECT_NE(cube.error().message.find("must be square"), std::string::npos) << cube.error().message;

  std::filesystem::remove(paths[4]);
  cube = loadCubeFaces(paths);
  ASSERT_FALSE(cube.ok());
  EXPECT_NE(cube.error().message.find(paths[4].string()), std::string::npos) << cube.error().message;
}

}  // namespace
}  // namespace prism
