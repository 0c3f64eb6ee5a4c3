// Hostile glTF files (issue 29's findings 1-7): every one an error naming the file and
// the problem, none a crash, an out-of-bounds read, an abort or a runaway allocation.
// A one-triangle scene is varied one member at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "image/screened_decode.hpp"
#include "image_diff.hpp"
#include "prism/image.hpp"
#include "prism/image/radiance_policy.hpp"
#include "prism/scene/gltf_loader.hpp"

namespace prism::scene {
namespace {

namespace fs = std::filesystem;

// One triangle: 3 positions (36 bytes) and nothing else.
const char* kTriangle = R"({
 "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], NODES
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "buffers": [{"uri": "triangle.bin", "byteLength": 36}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "byteOffset": OFFSET, "componentType": 5126, "count": COUNT, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}] MORE
})";

class HostileGltf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::testOutputDir()) / "gltf_hostile" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(dir_ / "triangle.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(positions), 36);
  }

  // The triangle with its placeholders replaced.
  fs::path write(const std::string& offset = "0", const std::string& count = "3",
                 const std::string& more = "", const std::string& nodes = R"("nodes": [{"mesh": 0}],)") {
    std::string json = kTriangle;
    for (const auto& [key, value] :
         {std::pair{std::string("OFFSET"), offset}, {"COUNT", count}, {"MORE", more}, {"NODES", nodes}})
      json.replace(json.find(key), key.size(), value);
    const fs::path path = dir_ / "scene.gltf";
    std::ofstream(path) << json;
    return path;
  }

  static void expectError(const fs::path& path, const std::string& part,
                          const GltfLoadOptions& options = {}) {
    const auto scene = loadGltf(path, options);
    ASSERT_FALSE(scene.ok()) << "loading should fail";
    EXPECT_NE(scene.error().message.find(path.string()), std::string::npos) << scene.error().message;
    EXPECT_NE(scene.error().message.find(part), std::string::npos)
        << "no '" << part << "' in " << scene.error().message;
  }

  fs::path dir_;
};

TEST_F(HostileGltf, TheTriangleItselfLoads) { ASSERT_TRUE(loadGltf(write()).ok()); }

// Finding 1: 2^64 - 24 + 36 wrapped to 12 and read 24 bytes before the buffer.
TEST_F(HostileGltf, AByteOffsetNearTwoToThe64IsRefusedNotWrapped) {
  expectError(write("18446744073709551592"), "run past the buffer view's 36 bytes");
}

// Finding 2: 2^62 + 1 elements passed the check and aborted in std::vector.
TEST_F(HostileGltf, ACountOfTwoToThe62PlusOneIsRefused) {
  expectError(write("0", "4611686018427387905"), "4611686018427387905 elements of 12 bytes");
}

// Finding 3: 200,000 nested '[' in extras overflowed the parser's stack.
TEST_F(HostileGltf, JsonNestedPastTheDepthLimitIsRefusedBeforeParsing) {
  const std::string deep = ", \"extras\": " + std::string(200000, '[') + std::string(200000, ']');
  expectError(write("0", "3", deep), "its JSON nests deeper than 64 levels");
  // Brackets inside strings are text, not nesting.
  ASSERT_TRUE(loadGltf(write("0", "3", ", \"extras\": \"" + std::string(1000, '[') + "\"")).ok());
}

// Finding 4: 40 nodes each listing the next one twice made 2^40 instances.
TEST_F(HostileGltf, ANodeGraphThatIsNotAForestIsRefused) {
  std::string nodes = R"("nodes": [)";
  for (int i = 0; i < 40; ++i)
    nodes += "{\"mesh\": 0, \"children\": [" +
             (i < 39 ? std::to_string(i + 1) + ", " + std::to_string(i + 1) : "") + "]}" +
             (i < 39 ? ", " : "");
  nodes += "],";
  expectError(write("0", "3", "", nodes),
              "node 1 is a child of node 0 and of node 0: glTF's nodes must form trees");
  // A scene listing a root twice, and a root that is someone's child.
  std::string twice = write("0", "3", "", R"("nodes": [{"mesh": 0}],)").string();
  std::string json;
  std::getline(std::ifstream(twice), json, '\0');
  json.replace(json.find(R"("nodes": [0])"), 12, R"("nodes": [0, 0])");
  std::ofstream(twice) << json;
  expectError(twice, "scene 0: node 0 is listed twice");
}

// Finding 6: an extension Prism does not implement, required, was ignored.
TEST_F(HostileGltf, ARequiredExtensionPrismDoesNotImplementIsNamed) {
  expectError(write("0", "3", R"(, "extensionsRequired": ["KHR_draco_mesh_compression"])"),
              "it requires the extension KHR_draco_mesh_compression, which Prism does not implement");
  ASSERT_TRUE(loadGltf(write("0", "3", R"(, "extensionsRequired": ["KHR_texture_transform"])")).ok());
}

// Finding 7: an empty allowed root (--asset-root '') threw std::filesystem_error.
TEST_F(HostileGltf, AnEmptyAllowedRootIsAnError) {
  GltfLoadOptions options;
  options.allowedRoot = fs::path();
  expectError(write(), "the allowed root (--asset-root) is an empty path", options);
}

// A PNG whose header claims width x height, with one empty compressed block of data: what
// the screen must refuse from the header alone. (stb_image checks no CRC but IEND's.)
std::string pngClaiming(uint32_t width, uint32_t height) {
  const auto big32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  const auto chunk = [&](const char* type, const std::string& data) {
    return big32(uint32_t(data.size())) + type + data + big32(0);
  };
  const std::string header = big32(width) + big32(height) + std::string{8, 6, 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) +
         chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) +
         std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12);  // IEND with its CRC: what the end check reads
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= uint8_t(bytes[i + 2]);
    out += digits[v >> 18 & 63];
    out += digits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

// Finding 5: glTF textures skipped the screen --env images pass (a PNG of 16384^2 reached
// 10.5 GB); from a file and from a data uri alike they now take it.
TEST_F(HostileGltf, TextureImagesTakeTheImageScreenFromAFileOrADataUri) {
  std::ofstream(dir_ / "huge.png", std::ios::binary) << pngClaiming(16384, 16384);
  expectError(write("0", "3", R"(, "images": [{"uri": "huge.png"}])"),
              "PNG header claims 16384x16384 pixels");
  expectError(
      write("0", "3",
            R"(, "images": [{"uri": "data:image/png;base64,)" + base64(pngClaiming(16384, 16384)) + "\"}]"),
      "PNG header claims 16384x16384 pixels");
}

// Findings 16-20: numbers that are not a scene. A camera below the triangle's node.
std::string withCamera(const std::string& camera, const std::string& node = R"("translation": [0, 0, 5])") {
  return R"("nodes": [{"mesh": 0, "children": [1]}, {"camera": 0, )" + node + R"(}], "cameras": [)" + camera +
         "],";
}

TEST_F(HostileGltf, ACameraWithoutZfarHasAnInfiniteProjection) {
  auto scene = loadGltf(write(
      "0", "3", "", withCamera(R"({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}})")));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->cameras.size(), 1u);
  EXPECT_TRUE(std::isinf(scene->cameras[0].zfar));
  // A point 1500 in front of the camera (past the old far plane of 1000) lies inside the depth range.
  const math::ViewCamera camera = scene->cameras[0].viewCamera(1.0f);
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(0.0f, 0.0f, 5.0f - 1500.0f, 1.0f);
  EXPECT_GT(clip.z / clip.w, 0.99f);
  EXPECT_LT(clip.z / clip.w, 1.0f);
}

TEST_F(HostileGltf, ANearPlaneBeyondTheWholeSceneIsRefused) {
  expectError(write("0", "3", "",
                    withCamera(R"({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 2000}})")),
              "znear 2000.000000 lies beyond everything in the scene");
}

TEST_F(HostileGltf, ACameraOrLightOnASingularTransformIsRefused) {
  const std::string camera = R"({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}})";
  expectError(write("0", "3", "", withCamera(camera, R"("scale": [0, 0, 0])")),
              "camera: its world transform is singular");
  expectError(write("0", "3", "", withCamera(camera, R"("matrix": [0,0,0,0, 0,0,0,0, 0,0,0,0, 0,0,0,0])")),
              "camera: its world transform is singular");
  expectError(
      write("0", "3", R"(, "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional"}]}})",
            R"("nodes": [{"mesh": 0, "children": [1]}, {"scale": [0, 0, 0],
                        "extensions": {"KHR_lights_punctual": {"light": 0}}}],)"),
      "KHR_lights_punctual: its world transform is singular");
}

TEST_F(HostileGltf, GeometryPastTheLargestWorldCoordinateIsRefused) {
  expectError(write("0", "3", "", R"("nodes": [{"mesh": 0, "scale": [1e30, 1e30, 1e30]}],)"),
              "in world space, past the");
  const float huge[9] = {-3e38f, 0, 0, 3e38f, 0, 0, 0, 3e38f, 0};
  std::ofstream(dir_ / "triangle.bin", std::ios::binary).write(reinterpret_cast<const char*>(huge), 36);
  expectError(write(), "in world space, past the");
}

TEST_F(HostileGltf, AMeshWithNoPrimitivesIsRefused) {
  std::string json = write().string(), text;
  std::getline(std::ifstream(json), text, '\0');
  text.replace(text.find("\"meshes\": ["), 11, R"("meshes": [{"name": "empty", "primitives": []}, )");
  text.replace(text.find(R"({"mesh": 0})"), 11, R"({"mesh": 1})");
  std::ofstream(json) << text;
  expectError(json, "mesh 0 'empty': has no primitives");
}

TEST_F(HostileGltf, MaterialFactorsOutsideGltfsRangesAreRefused) {
  for (const char* material :
       {R"({"pbrMetallicRoughness": {"baseColorFactor": [1e38, 1, 1, 1]}})",
        R"({"emissiveFactor": [1e38, 0, 0]})", R"({"pbrMetallicRoughness": {"roughnessFactor": -1}})"}) {
    expectError(write("0", "3", std::string(R"(, "materials": [)") + material + "]"), "must be in [0, 1]");
  }
  expectError(write("0", "3", R"(, "materials": [{"emissiveFactor": [1, 1, 1],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 1e38}}}])"),
              "emissiveStrength must be from 0 to");
}

// Finding 21: a texel of 3e38 overflowed every sum into black.
TEST(RadiancePolicy, RadiancePastTheLargestPrismIntegratesIsClampedAndCounted) {
  ImageRgba32f image = ImageRgba32f::filled(4, 2, 1.0f, 1.0f, 1.0f);
  image.at(1, 1)[0] = 3e38f;
  image.at(2, 0)[2] = 2e12f;
  auto repairs = applyRadiancePolicy(image, "sun.exr");
  ASSERT_TRUE(repairs.ok()) << repairs.error().message;
  EXPECT_EQ(repairs->tooBright, 2u);
  EXPECT_EQ(image.at(1, 1)[0], kMaxRadiance);
  EXPECT_EQ(image.at(2, 0)[2], kMaxRadiance);
  EXPECT_EQ(image.at(1, 1)[1], 1.0f);
  EXPECT_NE(repairs->summary("sun.exr").find("sun.exr: 2 texels brighter than"), std::string::npos);
}

// One pixel budget for all of a file's images: an image past what is left is refused
// before it is decoded.
TEST(ScreenedDecode, ThePixelBudgetIsSharedAndRefusedBeforeDecoding) {
  const fs::path png = fs::path(test::testOutputDir()) / "screened_decode_2x2.png";
  ASSERT_TRUE(writePng(png, ImageRgba32f::filled(2, 2, 1, 0, 0)).ok());
  std::vector<uint8_t> bytes;
  {
    std::ifstream file(png, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  uint64_t budget = 7;
  auto first = image::decodePngOrJpeg(bytes, &budget);
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_EQ(first->width, 2);
  EXPECT_EQ(budget, 3u);
  auto second = image::decodePngOrJpeg(bytes, &budget);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find("2x2 pixels: past what is left (3)"), std::string::npos)
      << second.error().message;
}

}  // namespace
}  // namespace prism::scene
