// OpenEXR cube environment maps: each pixel holds the value at OpenEXR's own direction
// for it (a resample of Prism's texel centres, both ways), other tools see the envmap
// attribute, bad files are errors.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfEnvmap.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <glm/geometric.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image/exr_io.hpp"
#include "image_diff.hpp"
#include "math/cube_map.hpp"
#include "prism/image.hpp"
#include "test_cubes.hpp"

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


glm::vec3 smoothSky(const glm::vec3& d) { return {1.5f + d.x, 2.0f + d.y * d.y, 1.2f + 0.5f * d.z}; }

TEST_F(ExrCube, ARoundTripIsAResampleThatKeepsASmoothEnvironment) {
  // Not a permutation any more: the file holds values at OpenEXR's directions.
  const CubeRgba32f cube = test::cubeFromDirections(16, smoothSky);
  for (const ExrPixelType type : {ExrPixelType::Float, ExrPixelType::Half}) {
    const fs::path path = dir_ / (type == ExrPixelType::Float ? "float.exr" : "half.exr");
    ASSERT_TRUE(writeExrCube(path, cube, type).ok());
    const auto loaded = loadExrCube(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->size, 16u);
    float worst = 0.0f;
    for (int face = 0; face < 6; ++face) {
      for (size_t i = 0; i < cube.faces[face].pixels.size(); ++i) {
        worst = std::max(worst, std::abs(loaded->faces[face].pixels[i] / cube.faces[face].pixels[i] - 1.0f));
      }
    }
    EXPECT_LT(worst, 0.01f) << (type == ExrPixelType::Float ? "float" : "half");
  }
}

// Each pixel of a written cube EXR, read as a plain strip, against f at OpenEXR's own
// direction for that pixel: the worst angle between the stored direction and it.
float worstStoredAngle(const fs::path& path, uint32_t size) {
  const auto exr = image::readExr(path, 32768);  // the strip's pixels (loadImage refuses a cube)
  EXPECT_TRUE(exr.ok()) << exr.error().message;
  if (!exr.ok()) return 180.0f;
  const ImageRgba32f strip{exr->width, exr->height, exr->rgba};
  const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(int(size) - 1, 6 * int(size) - 1));
  float worst = 0.0f;
  for (int face = 0; face < 6; ++face) {
    for (uint32_t py = 0; py < size; ++py) {
      for (uint32_t px = 0; px < size; ++px) {
        const Imath::V2f pif{float(px), float(py)};
        const Imath::V2f at = Imf::CubeMap::pixelPosition(Imf::CubeMapFace(face), window, pif);
        const Imath::V3f expected = Imf::CubeMap::direction(Imf::CubeMapFace(face), window, pif).normalized();
        const float* stored = strip.at(uint32_t(at.x), uint32_t(at.y));
        const float cosine = glm::dot(glm::normalize(glm::vec3(stored[0], stored[1], stored[2])),
                                      glm::vec3(expected.x, expected.y, expected.z));
        worst = std::max(worst, std::acos(std::clamp(cosine, -1.0f, 1.0f)) * 180.0f / 3.14159265f);
      }
    }
  }
  return worst;
}

TEST_F(ExrCube, SmallLevelsHoldTheirValuesAtOpenExrsDirections) {
  // A direction-coded environment's 2 x 2 and 1 x 1 levels. OpenEXR puts a 2 x 2 face's
  // pixels on the cube's corners; storing Vulkan's texel centres there, as Prism did, was
  // 19.5 degrees off at 2 x 2 (3.8 at 8 x 8; now 0.02 and 1.4, bilinear at the edges).
  const auto direction = [](const glm::vec3& d) { return d; };
  for (const uint32_t size : {1u, 2u, 8u}) {
    const fs::path path = dir_ / ("level" + std::to_string(size) + ".exr");
    ASSERT_TRUE(writeExrCube(path, test::cubeFromDirections(size, direction), ExrPixelType::Float).ok());
    const float worst = worstStoredAngle(path, size);
    std::printf("%u x %u: worst %.3f degrees\n", size, size, worst);
    EXPECT_LT(worst, size == 8 ? 2.0f : 0.05f) << size << " x " << size;
  }
}

TEST_F(ExrCube, ReadingAFileInOpenExrsConventionResamplesToTexelCentres) {
  // As another tool writes it: each pixel holds the direction OpenEXR assigns to it (read
  // as a permutation, as Prism did, 19.5 degrees off at 2 x 2 and 3.8 at 8 x 8).
  for (const int size : {2, 8}) {
    const fs::path path = dir_ / ("foreign" + std::to_string(size) + ".exr");
    const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(size - 1, 6 * size - 1));
    std::vector<Imf::Rgba> pixels(size_t(size) * 6 * size);
    for (int face = 0; face < 6; ++face) {
      for (int py = 0; py < size; ++py) {
        for (int px = 0; px < size; ++px) {
          const Imath::V2f pif{float(px), float(py)};
          const Imath::V2f at = Imf::CubeMap::pixelPosition(Imf::CubeMapFace(face), window, pif);
          const Imath::V3f d = Imf::CubeMap::direction(Imf::CubeMapFace(face), window, pif).normalized();
          pixels[size_t(at.y) * size + size_t(at.x)] = Imf::Rgba(d.x, d.y, d.z, 1.0f);
        }
      }
    }
    Imf::Header header(size, 6 * size);
    Imf::addEnvmap(header, Imf::ENVMAP_CUBE);
    {
      Imf::RgbaOutputFile file(path.c_str(), header, Imf::WRITE_RGBA);
      file.setFrameBuffer(pixels.data(), 1, size_t(size));
      file.writePixels(6 * size);
    }
    const auto cube = loadExrCube(path);
    ASSERT_TRUE(cube.ok()) << cube.error().message;
    float worst = 0.0f;
    for (uint32_t face = 0; face < 6; ++face) {
      for (uint32_t y = 0; y < uint32_t(size); ++y) {
        for (uint32_t x = 0; x < uint32_t(size); ++x) {
          const float* p = cube->faces[face].at(x, y);
          const float cosine = glm::dot(glm::normalize(glm::vec3(p[0], p[1], p[2])),
                                        math::cubeTexelDirection(math::CubeFace(face), x, y, uint32_t(size)));
          worst = std::max(worst, std::acos(std::clamp(cosine, -1.0f, 1.0f)) * 180.0f / 3.14159265f);
        }
      }
    }
    std::printf("read %d x %d: worst %.3f degrees\n", size, size, worst);
    EXPECT_LT(worst, size == 2 ? 3.0f : 0.5f) << size << " x " << size;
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

// Issue 29, finding 22: a cube EXR given where an equirect is read was baked as one (a
// garbage probe, exit 0). It is refused naming what it is.
TEST_F(ExrCube, LoadImageRefusesACubeNamingWhatItIs) {
  const fs::path cube = dir_ / "environment.exr";
  ASSERT_TRUE(writeExrCube(cube, numberedCube(8)).ok());
  const auto loaded = loadImage(cube);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find(cube.string() + ": is a cube environment map"), std::string::npos)
      << loaded.error().message;
}

// Finding 23: a grey (Y only) EXR was refused with OpenEXR's "Frame buffer slice name
// cannot be an empty string". Its Y lands in red, green and blue.
TEST_F(ExrCube, AGreyExrIsReadAsGrey) {
  const fs::path grey = dir_ / "grey.exr";
  {
    Imf::Header header(3, 2);
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(grey.string().c_str(), header);
    const float values[6] = {0.5f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f};
    Imf::FrameBuffer frame;
    frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(values)),
                                 sizeof(float), 3 * sizeof(float)));
    file.setFrameBuffer(frame);
    file.writePixels(2);
  }
  const auto loaded = loadImage(grey);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->width, 3u);
  const float* p = loaded->at(2, 1);
  EXPECT_EQ(p[0], 16.0f);
  EXPECT_EQ(p[1], 16.0f);
  EXPECT_EQ(p[2], 16.0f);
  EXPECT_EQ(p[3], 1.0f);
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
