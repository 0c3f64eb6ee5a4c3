// glTF scenes: hierarchy, cameras, materials with textures, samplers and extensions;
// GLB; and bad files, each an error naming the file and the element.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "image_diff.hpp"
#include "prism/scene/gltf_loader.hpp"

namespace prism::scene {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> quadBuffer(uint16_t lastIndex = 3) {
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uvs[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const uint16_t indices[] = {0, 1, 2, 0, 2, lastIndex};
  std::vector<uint8_t> bytes(140);
  std::memcpy(bytes.data(), positions, 48);
  std::memcpy(bytes.data() + 48, normals, 48);
  std::memcpy(bytes.data() + 96, uvs, 32);
  std::memcpy(bytes.data() + 128, indices, 12);
  return bytes;
}

const char* kQuadJson = R"({
 "asset": {"version": "2.0"},
 "scene": 0, "scenes": [{"nodes": [0, 2]}],
 "nodes": [{"name": "parent", "translation": [1, 2, 3], "children": [1]},
           {"name": "child", "mesh": 0, "scale": [2, 2, 2]},
           {"name": "eye", "camera": 0, "translation": [0, 0, 5]}],
 "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "aspectRatio": 1.5, "znear": 0.1, "zfar": 50}}],
 "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                             "indices": 3, "material": 0}]}],
 "materials": [{"name": "glowing",
                "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.6, 0.7, 1], "metallicFactor": 0.25,
                                         "roughnessFactor": 0.75,
                                         "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform":
                                             {"offset": [0.5, 0.25], "scale": [2, 3], "rotation": 0.5}}}},
                "emissiveFactor": [1, 0.5, 0.25],
                "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}],
 "extensionsUsed": ["KHR_materials_emissive_strength", "KHR_texture_transform"],
 "textures": [{"source": 0, "sampler": 0}],
 "samplers": [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33648}],
 "images": [{"uri": "checker.png"}],
 "buffers": [{"uri": "quad.bin", "byteLength": 140}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 128}, {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
 "accessors": [
  {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
  {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC3"},
  {"bufferView": 0, "byteOffset": 96, "componentType": 5126, "count": 4, "type": "VEC2"},
  {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 6, "type": "SCALAR"}]
})";

class Gltf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::testOutputDir()) / "gltf" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ImageRgba32f checker = ImageRgba32f::filled(2, 2, 1, 1, 1);
    checker.at(1, 0)[0] = checker.at(0, 1)[0] = 0.0f;
    ASSERT_TRUE(writePng(dir_ / "checker.png", checker).ok());
    writeBinary(dir_ / "quad.bin", quadBuffer());
  }

  static void writeBinary(const fs::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }

  fs::path write(const std::string& json, const std::string& name = "scene.gltf") {
    const fs::path path = dir_ / name;
    std::ofstream(path) << json;
    return path;
  }

  // Replaces `from` (which must occur) by `to` in the quad scene.
  fs::path variant(const std::string& from, const std::string& to) {
    std::string json = kQuadJson;
    const size_t at = json.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    json.replace(at, from.size(), to);
    return write(json);
  }

  void expectError(const fs::path& path, std::initializer_list<std::string> parts) {
    const auto scene = loadGltf(path);
    ASSERT_FALSE(scene.ok()) << "loading should fail";
    EXPECT_NE(scene.error().message.find(path.string()), std::string::npos) << scene.error().message;
    for (const std::string& part : parts) {
      EXPECT_NE(scene.error().message.find(part), std::string::npos)
          << "missing '" << part << "' in " << scene.error().message;
    }
  }

  fs::path dir_;
};

TEST_F(Gltf, LoadsHierarchyCamerasMaterialsTexturesAndExtensions) {
  const auto scene = loadGltf(write(kQuadJson));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->instances.size(), 1u);
  ASSERT_EQ(scene->vertices.size(), 4u);
  ASSERT_EQ(scene->indices.size(), 6u);
  // parent translate (1,2,3) x child scale 2: vertex (1,1,0) lands at (3,4,3).
  const glm::vec4 corner = scene->instances[0].world * glm::vec4(scene->vertices[2].position, 1.0f);
  EXPECT_NEAR(corner.x, 3.0f, 1e-6f);
  EXPECT_NEAR(corner.y, 4.0f, 1e-6f);
  EXPECT_NEAR(corner.z, 3.0f, 1e-6f);
  EXPECT_NEAR(scene->probe.x, 1.0f, 1e-6f);  // centre of the placed quad
  EXPECT_NEAR(scene->probe.y, 2.0f, 1e-6f);

  ASSERT_EQ(scene->cameras.size(), 1u);
  EXPECT_FLOAT_EQ(scene->cameras[0].yfov, 0.7f);
  EXPECT_FLOAT_EQ(scene->cameras[0].aspect, 1.5f);
  EXPECT_FLOAT_EQ(scene->cameras[0].world[3][2], 5.0f);

  const Material& material = scene->materials[scene->meshes[0].primitives[0].material];
  EXPECT_EQ(material.name, "glowing");
  EXPECT_FLOAT_EQ(material.baseColor.g, 0.6f);
  EXPECT_FLOAT_EQ(material.metallic, 0.25f);
  EXPECT_FLOAT_EQ(material.roughness, 0.75f);
  EXPECT_FLOAT_EQ(material.emissive.r, 4.0f) << "emissiveFactor x KHR_materials_emissive_strength";
  EXPECT_FLOAT_EQ(material.emissive.b, 1.0f);
  EXPECT_EQ(material.baseColorTexture.texture, 0);
  EXPECT_FLOAT_EQ(material.baseColorTexture.offset.x, 0.5f);
  EXPECT_FLOAT_EQ(material.baseColorTexture.scale.y, 3.0f);
  EXPECT_FLOAT_EQ(material.baseColorTexture.rotation, 0.5f);

  ASSERT_EQ(scene->textures.size(), 1u);
  EXPECT_TRUE(scene->textures[0].srgb) << "used as base colour";
  EXPECT_EQ(scene->textures[0].magFilter, Filter::Nearest);
  EXPECT_EQ(scene->textures[0].wrapU, Wrap::ClampToEdge);
  EXPECT_EQ(scene->textures[0].wrapV, Wrap::MirroredRepeat);
  ASSERT_EQ(scene->images.size(), 1u);
  EXPECT_FLOAT_EQ(scene->images[0].at(1, 0)[0], 0.0f);
  EXPECT_FLOAT_EQ(scene->images[0].at(0, 0)[0], 1.0f);
}

// The quad as GLB: header, JSON chunk, BIN chunk (the buffer without a uri).
std::vector<uint8_t> quadGlb() {
  std::string json = kQuadJson;
  const std::string uri = R"("uri": "quad.bin", )";
  json.erase(json.find(uri), uri.size());
  while (json.size() % 4 != 0) json += ' ';
  const std::vector<uint8_t> bin = quadBuffer();
  std::vector<uint8_t> glb;
  auto put32 = [&](uint32_t value) {
    for (int i = 0; i < 4; ++i) glb.push_back(uint8_t(value >> (8 * i)));
  };
  put32(0x46546C67);  // "glTF"
  put32(2);
  put32(uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  put32(uint32_t(json.size()));
  put32(0x4E4F534A);  // "JSON"
  glb.insert(glb.end(), json.begin(), json.end());
  put32(uint32_t(bin.size()));
  put32(0x004E4942);  // "BIN\0"
  glb.insert(glb.end(), bin.begin(), bin.end());
  return glb;
}

TEST_F(Gltf, LoadsGlb) {
  writeBinary(dir_ / "scene.glb", quadGlb());
  const auto scene = loadGltf(dir_ / "scene.glb");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->indices.size(), 6u);
}

// Cut anywhere, a GLB is an error naming it; a corrupted header or chunk length never
// crashes the loader or reads past the file (the asan preset checks the latter).
TEST_F(Gltf, EveryTruncatedGlbIsAnErrorAndNoCorruptionCrashes) {
  const std::vector<uint8_t> glb = quadGlb();
  const fs::path cut = dir_ / "cut.glb";
  for (size_t length = 0; length < glb.size(); ++length) {
    writeBinary(cut, std::vector<uint8_t>(glb.begin(), glb.begin() + std::ptrdiff_t(length)));
    const auto scene = loadGltf(cut);
    ASSERT_FALSE(scene.ok()) << "a GLB cut to " << length << " of " << glb.size() << " bytes was accepted";
    EXPECT_NE(scene.error().message.find(cut.string()), std::string::npos) << scene.error().message;
  }
  // Header (magic, version, length) and the JSON chunk's length and type.
  int refused = 0;
  for (size_t at = 0; at < 20; ++at) {
    for (const uint8_t value : {uint8_t(0x00), uint8_t(0x7F), uint8_t(0xFF)}) {
      std::vector<uint8_t> bytes = glb;
      if (bytes[at] == value) continue;
      bytes[at] = value;
      writeBinary(cut, bytes);
      refused += loadGltf(cut).ok() ? 0 : 1;
    }
  }
  EXPECT_GT(refused, 30) << "most header corruptions must be refused";
}

// The quad with a transmissive, dispersive material and a spot light on a rotated node.
std::string opticsJson() {
  std::string json = kQuadJson;
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = json.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    json.replace(at, from.size(), to);
  };
  replace(R"("extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}})",
          R"("doubleSided": true, "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4},
              "KHR_materials_ior": {"ior": 1.33}, "KHR_materials_transmission": {"transmissionFactor": 0.9},
              "KHR_materials_volume": {"thicknessFactor": 0.5, "attenuationDistance": 2,
                                       "attenuationColor": [0.9, 0.8, 0.7]},
              "KHR_materials_dispersion": {"dispersion": 0.25}})");
  replace(R"("scenes": [{"nodes": [0, 2]}])", R"("scenes": [{"nodes": [0, 2, 3]}])");
  replace(R"({"name": "eye", "camera": 0, "translation": [0, 0, 5]}])",
          R"({"name": "eye", "camera": 0, "translation": [0, 0, 5]},
           {"name": "lamp", "translation": [0, 3, 0], "rotation": [-0.7071068, 0, 0, 0.7071068],
            "extensions": {"KHR_lights_punctual": {"light": 0}}}],
 "extensions": {"KHR_lights_punctual": {"lights": [{"name": "spot", "type": "spot", "color": [1, 0.5, 0.25],
     "intensity": 20, "range": 10, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}}]}})");
  return json;
}

TEST_F(Gltf, LoadsTransmissionVolumeIorDispersionAndPunctualLights) {
  const auto scene = loadGltf(write(opticsJson()));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const Material& m = scene->materials[0];
  EXPECT_TRUE(m.doubleSided);
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  EXPECT_FLOAT_EQ(m.transmission, 0.9f);
  EXPECT_FLOAT_EQ(m.thickness, 0.5f);
  EXPECT_FLOAT_EQ(m.attenuationDistance, 2.0f);
  EXPECT_FLOAT_EQ(m.attenuationColor.b, 0.7f);
  EXPECT_FLOAT_EQ(m.dispersion, 0.25f);
  ASSERT_EQ(scene->lights.size(), 1u);
  const Light& light = scene->lights[0];
  EXPECT_EQ(light.type, LightType::Spot);
  EXPECT_FLOAT_EQ(light.intensity, 20.0f);
  EXPECT_FLOAT_EQ(light.color.g, 0.5f);
  EXPECT_FLOAT_EQ(light.range, 10.0f);
  EXPECT_FLOAT_EQ(light.outerConeAngle, 0.5f);
  EXPECT_NEAR(light.position.y, 3.0f, 1e-6f);
  EXPECT_NEAR(light.direction.y, -1.0f, 1e-5f) << "local -Z turned down by the node's rotation";
}

TEST_F(Gltf, BadOpticsAndLightsAreErrors) {
  auto variantOf = [&](const std::string& from, const std::string& to) {
    std::string json = opticsJson();
    const size_t at = json.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    json.replace(at, from.size(), to);
    return write(json);
  };
  expectError(variantOf(R"("ior": 1.33)", R"("ior": 0.5)"),
              {"material 0 'glowing'", "KHR_materials_ior", "ior"});
  expectError(variantOf(R"("transmissionFactor": 0.9)", R"("transmissionFactor": "lots")"),
              {"KHR_materials_transmission", "transmissionFactor"});
  expectError(variantOf(R"("attenuationColor": [0.9, 0.8, 0.7])", R"("attenuationColor": [0.9, 0.8])"),
              {"KHR_materials_volume", "attenuationColor"});
  expectError(variantOf(R"({"light": 0})", R"({"light": 4})"), {"node 3 'lamp'", "light 4 does not exist"});
  expectError(variantOf(R"("type": "spot")", R"("type": "area")"), {"light 0 'spot'", "area"});
  expectError(variantOf(R"("intensity": 20)", R"("intensity": -1)"), {"light 0 'spot'", "intensity"});
  expectError(variantOf(R"("innerConeAngle": 0.2)", R"("innerConeAngle": 0.7)"), {"light 0 'spot'", "cone"});
}

TEST_F(Gltf, ReadsPrismMaterialsDisplacement) {
  auto withDetail = [&](const std::string& detail) {
    std::string json = kQuadJson;
    const std::string from = R"("extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}})";
    json.replace(json.find(from), from.size(),
                 R"("extensions": {"PRISM_materials_displacement": )" + detail + "}");
    return write(json);
  };
  auto scene = loadGltf(
      withDetail(R"({"heightTexture": {"index": 0}, "scale": 0.1, "bias": -0.05, "technique": "relief"})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->materials[0].heightTexture.texture, 0);
  EXPECT_EQ(scene->materials[0].parallax, Parallax::Relief);
  EXPECT_FLOAT_EQ(scene->materials[0].displacementScale, 0.1f);
  EXPECT_FLOAT_EQ(scene->materials[0].displacementBias, -0.05f);
  scene = loadGltf(withDetail(R"({"heightTexture": {"index": 0}, "scale": 0.02})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->materials[0].displacement, Displacement::Tessellation) << "the default technique";
  expectError(withDetail(R"({"heightTexture": {"index": 3}})"),
              {"PRISM_materials_displacement", "heightTexture 3 does not exist"});
  expectError(withDetail(R"({"scale": 1})"), {"PRISM_materials_displacement", "heightTexture must be"});
  expectError(withDetail(R"({"heightTexture": {"index": 0}, "technique": "wobble"})"),
              {"technique 'wobble'"});
  scene = loadGltf(
      withDetail(R"({"heightTexture": {"index": 0}, "technique": "relief", "selfShadowing": true})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->materials[0].parallaxShadows);
  expectError(withDetail(R"({"heightTexture": {"index": 0}, "selfShadowing": 1})"),
              {"selfShadowing must be"});
}

TEST_F(Gltf, ReadsAlphaModeMaskAndRefusesUnknownModes) {
  auto scene = loadGltf(
      variant(R"("name": "glowing",)", R"("name": "glowing", "alphaMode": "MASK", "alphaCutoff": 0.3,)"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->materials[0].alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(scene->materials[0].alphaCutoff, 0.3f);
  expectError(variant(R"("name": "glowing",)", R"("name": "glowing", "alphaMode": "FOGGY",)"),
              {"material 0 'glowing'", "alphaMode 'FOGGY'"});
}

TEST_F(Gltf, ReadsKhrMaterialsSpecularFactorAndTexture) {
  const std::string from = R"("extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}})";
  auto scene = loadGltf(variant(
      from,
      R"("extensions": {"KHR_materials_specular": {"specularFactor": 0.3, "specularTexture": {"index": 0}}})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FLOAT_EQ(scene->materials[0].specularFactor, 0.3f);
  EXPECT_EQ(scene->materials[0].specularTexture.texture, 0);
  scene = loadGltf(
      variant(from, R"("extensions": {"KHR_materials_specular": {"specularColorFactor": [1, 0.5, 0.25]}})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->materials[0].specularColor, glm::vec3(1, 0.5f, 0.25f));
  scene = loadGltf(
      variant(from, R"("extensions": {"KHR_materials_specular": {"specularColorTexture": {"index": 0}}})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->materials[0].specularColorTexture.texture, 0);
  EXPECT_TRUE(scene->textures[0].srgb) << "specular colour is sRGB-encoded colour";
  expectError(variant(from, R"("extensions": {"KHR_materials_specular": {"specularTexture": {"index": 7}}})"),
              {"KHR_materials_specular", "specularTexture 7 does not exist"});
  expectError(variant(from, R"("extensions": {"KHR_materials_specular": {"specularFactor": 2}})"),
              {"KHR_materials_specular", "specularFactor"});
}

TEST_F(Gltf, ReadsAlphaBlend) {
  auto scene = loadGltf(variant(R"("name": "glowing",)", R"("name": "glowing", "alphaMode": "BLEND",)"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->materials[0].alphaMode, AlphaMode::Blend);
}

TEST_F(Gltf, ReadsPrismLightMapOnTexcoord1AndProceduralPatterns) {
  const std::string from = R"("extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}})";
  auto scene = loadGltf(variant(from, R"("extensions": {
      "PRISM_materials_lightmap": {"lightMapTexture": {"index": 0, "texCoord": 1,
          "extensions": {"KHR_texture_transform": {"scale": [0.5, 0.25]}}}, "factor": [2, 2, 1.5]},
      "PRISM_materials_procedural": {"pattern": "marble", "colorA": [1, 0.9, 0.8], "scale": 3, "octaves": 4}})"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const Material& m = scene->materials[0];
  EXPECT_EQ(m.lightMapTexture.texture, 0);
  EXPECT_EQ(m.lightMapTexture.scale, glm::vec2(0.5f, 0.25f)) << "its KHR_texture_transform";
  EXPECT_EQ(m.lightMapFactor, glm::vec3(2, 2, 1.5f));
  EXPECT_EQ(m.procedural.pattern, Pattern::Marble);
  EXPECT_EQ(m.procedural.colorA, glm::vec3(1, 0.9f, 0.8f));
  EXPECT_FLOAT_EQ(m.procedural.scale, 3.0f);
  EXPECT_EQ(m.procedural.octaves, 4u);
  // Without TEXCOORD_1 in the file, uv1 is the primitive's uv.
  for (const Vertex& v : scene->vertices) EXPECT_EQ(v.uv1, v.uv);
  expectError(variant(from, R"("extensions": {"PRISM_materials_lightmap": {"factor": [1, 1, 1]}})"),
              {"material 0 'glowing'", "PRISM_materials_lightmap", "lightMapTexture is required"});
  expectError(
      variant(
          from,
          R"("extensions": {"PRISM_materials_lightmap": {"lightMapTexture": {"index": 0, "texCoord": 0}}})"),
      {"lightMapTexture texCoord 0: expected 1"});
  expectError(variant(from, R"("extensions": {"PRISM_materials_procedural": {"pattern": "plaid"}})"),
              {"PRISM_materials_procedural", "pattern 'plaid'"});
  expectError(
      variant(from, R"("extensions": {"PRISM_materials_procedural": {"pattern": "wood", "colorB": [1, 2]}})"),
      {"colorB must be 3 numbers"});
  expectError(
      variant(from, R"("extensions": {"PRISM_materials_procedural": {"pattern": "wood", "octaves": 99}})"),
      {"octaves must be a number from 1"});
  expectError(
      variant(R"("baseColorTexture": {"index": 0,)", R"("baseColorTexture": {"index": 0, "texCoord": 1,)"),
      {"base colour", "texCoord 1", "TEXCOORD_1 is for light maps only"});
}

TEST_F(Gltf, BadJsonIsAnError) {
  std::string json = kQuadJson;
  expectError(write(json.substr(0, json.size() / 2)), {});
}

TEST_F(Gltf, MissingBufferIsAnError) { expectError(variant("quad.bin", "missing.bin"), {"missing.bin"}); }

TEST_F(Gltf, AccessorOutOfRangeIsAnError) {
  expectError(variant(R"("count": 4, "type": "VEC3", "min")", R"("count": 40, "type": "VEC3", "min")"),
              {"accessor 0", "POSITION of mesh 0 'quad' primitive 0",
               "run past the buffer view's 128 bytes (buffer view 0)"});
}

TEST_F(Gltf, IndexOutOfRangeIsAnError) {
  writeBinary(dir_ / "quad.bin", quadBuffer(9));
  expectError(write(kQuadJson), {"accessor 3", "index 9", "out of range (4 vertices)"});
}

TEST_F(Gltf, WrongComponentTypeIsAnError) {
  expectError(variant(R"("byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min")",
                      R"("byteOffset": 0, "componentType": 5123, "count": 4, "type": "VEC3", "min")"),
              {"accessor 0", "POSITION", "component type 5123"});
}

TEST_F(Gltf, NonsenseCamerasAndNanPositionsAreErrorsNamingThem) {
  // Before, these rendered a uniform or black frame with exit 0.
  const std::string camera = R"("yfov": 0.7, "aspectRatio": 1.5, "znear": 0.1, "zfar": 50)";
  expectError(variant(camera, R"("yfov": 0, "aspectRatio": 1.5, "znear": 0.1, "zfar": 50)"),
              {"camera 0", "yfov 0.000000 is not in (0, pi)"});
  expectError(variant(camera, R"("yfov": 0.7, "aspectRatio": 1.5, "znear": 0.1, "zfar": 0.05)"),
              {"camera 0", "zfar 0.050000 must be beyond znear 0.100000"});
  expectError(variant(camera, R"("yfov": 0.7, "aspectRatio": 1.5, "znear": 0, "zfar": 50)"),
              {"camera 0", "znear"});
  std::vector<uint8_t> bin = quadBuffer();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bin.data() + 4 * 4, &nan, 4);  // vertex 1's y
  writeBinary(dir_ / "quad.bin", bin);
  expectError(write(kQuadJson), {"accessor 0", "POSITION of mesh 0 'quad' primitive 0", "element 1 is NaN"});
}

TEST_F(Gltf, MissingFileAndMissingTextureAreErrors) {
  expectError(dir_ / "nothing.gltf", {"no such file"});
  expectError(
      variant(R"("textures": [{"source": 0, "sampler": 0}])", R"("textures": [{"source": 7, "sampler": 0}])"),
      {"texture 0", "image 7 does not exist"});
}

}  // namespace
}  // namespace prism::scene
