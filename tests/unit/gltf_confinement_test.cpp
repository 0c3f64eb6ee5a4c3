// glTF uris confined to the glTF's folder (or an allowed root), regular files only, with a
// size limit: each refusal names the uri and says why, and nothing outside is read.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gltf_writer.hpp"
#include "image_diff.hpp"
#include "prism/image.hpp"
#include "prism/scene/gltf_loader.hpp"

namespace prism {
namespace {

namespace fs = std::filesystem;

class GltfConfinement : public ::testing::Test {
 protected:
  void SetUp() override {
    top_ = fs::path(test::testOutputDir()) / "gltf_confinement" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(top_);
    fs::create_directories(top_ / "asset");
    fs::create_directories(top_ / "secret");
    ASSERT_TRUE(test::writeSphereGltf(top_ / "asset" / "sphere.gltf", {.segments = 8, .rings = 4}));
  }

  // The asset's glTF with its buffer uri replaced by `uri`; returns its path.
  fs::path withBufferUri(const std::string& uri) {
    const fs::path gltf = top_ / "asset" / "sphere.gltf";
    std::ifstream in(gltf);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string original = R"("uri": "sphere.bin")";
    const size_t at = text.find(original);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, original.size(), R"("uri": ")" + uri + "\"");
    const fs::path edited = top_ / "asset" / "edited.gltf";
    std::ofstream(edited) << text;
    return edited;
  }

  std::string loadError(const fs::path& gltf, const scene::GltfLoadOptions& options = {}) {
    const auto scene = scene::loadGltf(gltf, options);
    EXPECT_FALSE(scene.ok()) << gltf << " loaded";
    return scene.ok() ? "" : scene.error().message;
  }

  fs::path top_;
};

TEST_F(GltfConfinement, ABufferOutsideTheFolderIsRefusedNamingTheUri) {
  fs::copy_file(top_ / "asset" / "sphere.bin", top_ / "secret" / "buf.bin");
  const std::string error = loadError(withBufferUri("../secret/buf.bin"));
  EXPECT_NE(error.find("../secret/buf.bin"), std::string::npos) << error;
  EXPECT_NE(error.find("leads outside " + fs::canonical(top_ / "asset").string()), std::string::npos) << error;
}

TEST_F(GltfConfinement, AnAllowedRootLetsItIn) {
  fs::copy_file(top_ / "asset" / "sphere.bin", top_ / "secret" / "buf.bin");
  const auto scene = scene::loadGltf(withBufferUri("../secret/buf.bin"), {.allowedRoot = top_});
  EXPECT_TRUE(scene.ok()) << scene.error().message;
}

TEST_F(GltfConfinement, AbsolutePathsAreRefused) {
  const std::string error = loadError(withBufferUri((top_ / "asset" / "sphere.bin").string()));
  EXPECT_NE(error.find("absolute paths are refused"), std::string::npos) << error;
  EXPECT_NE(loadError(withBufferUri("/etc/passwd")).find("absolute paths are refused"), std::string::npos);
}

TEST_F(GltfConfinement, ASymlinkThatLeadsOutsideIsRefused) {
  fs::copy_file(top_ / "asset" / "sphere.bin", top_ / "secret" / "buf.bin");
  fs::create_symlink(top_ / "secret" / "buf.bin", top_ / "asset" / "link.bin");
  const std::string error = loadError(withBufferUri("link.bin"));
  EXPECT_NE(error.find("link.bin"), std::string::npos) << error;
  EXPECT_NE(error.find("leads outside"), std::string::npos) << error;
  // A link that stays inside is fine.
  fs::create_symlink(top_ / "asset" / "sphere.bin", top_ / "asset" / "inside.bin");
  EXPECT_TRUE(scene::loadGltf(withBufferUri("inside.bin")).ok());
}

TEST_F(GltfConfinement, FifosAndDevicesAreRefusedWithoutBlocking) {
  // Before, reading a FIFO waited for a writer forever (the tools were killed at 10 s).
  ASSERT_EQ(::mkfifo((top_ / "asset" / "fifo.bin").c_str(), 0600), 0);
  std::string error = loadError(withBufferUri("fifo.bin"));
  EXPECT_NE(error.find("fifo.bin"), std::string::npos) << error;
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  fs::create_symlink("/dev/zero", top_ / "asset" / "zero.bin");
  error = loadError(withBufferUri("zero.bin"), {.allowedRoot = "/"});
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
}

TEST_F(GltfConfinement, FilesOverTheSizeLimitAreRefusedSayingTheLimit) {
  const std::string error = loadError(top_ / "asset" / "sphere.gltf", {.maxFileBytes = 100});
  EXPECT_NE(error.find("over the limit of 100"), std::string::npos) << error;
}

TEST_F(GltfConfinement, AnImageOutsideIsRefusedNamingItsUri) {
  ASSERT_TRUE(writePng(top_ / "secret" / "texture.png", ImageRgba32f::filled(2, 2, 1, 0, 0)).ok());
  ASSERT_TRUE(test::writeSphereGltf(
      top_ / "asset" / "textured.gltf",
      {.segments = 8,
       .rings = 4,
       .materialJson = R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})",
       .moreJson = R"("images": [{"uri": "../secret/texture.png"}], "textures": [{"source": 0}])"}));
  const std::string error = loadError(top_ / "asset" / "textured.gltf");
  EXPECT_NE(error.find("uri '../secret/texture.png' not read: it leads outside"), std::string::npos) << error;
}

}  // namespace
}  // namespace prism
