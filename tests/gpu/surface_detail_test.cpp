// Surface detail in the forward pass: a height map bump-mapped in the shader shades like
// the normal map Prism derives from it on the CPU; a constant normal-map texel tilts the
// Lambert term exactly as T x + B y + N z says, with the bitangent sign and normalScale
// respected; parallax occlusion and relief mapping match the tessellation-displaced
// height field. Lit by one directional light through the classic model's diffuse term only.
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

#include "forward_scenes.hpp"
#include "image/normal_from_height.hpp"
#include "scene/mesh_builder.hpp"
#include "test_cubes.hpp"

namespace prism {
namespace {

class SurfaceDetailTest : public test::ForwardRenderTest {
 protected:
  static constexpr uint32_t kSize = 64;
  const glm::vec3 kToLight = glm::normalize(glm::vec3(0.5f, 0.3f, 1.0f));

  // A 4 x 4 quad facing +Z (tangent +X, bitangent +Y), diffuse only, one texture.
  static scene::Scene panel(const ImageRgba32f& texture, bool heightMap, float scale,
                            float tangentSign = 1.0f) {
    scene::Scene scene;
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 0.0f, .diffuse = 1.0f, .specular = 0.0f};
    scene.images.push_back(texture);
    scene.textures.push_back(scene::Texture{0});
    (heightMap ? m.heightTexture : m.normalTexture).texture = 0;
    (heightMap ? m.bumpScale : m.normalScale) = scale;
    scene.materials.push_back(m);
    scene::MeshBuilder builder(scene);
    builder.quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0}, 0);
    builder.finish("panel");
    for (scene::Vertex& v : scene.vertices) v.tangent.w = tangentSign;
    return scene;
  }

  Result<render::Frame> render(const scene::Scene& lit) {
    scene::Scene scene = lit;
    scene.lights.push_back(test::directionalLight(-kToLight));
    static const CubeRgba32f black = test::uniformCube(8, glm::vec3(0.0f));
    const math::ViewCamera camera = math::lookAtCamera({0, 0, 4}, glm::vec3(0.0f), 0.9f, 1.0f, 0.1f, 20.0f);
    return renderLinear(scene, black, camera, kSize, kSize);
  }
};

TEST_F(SurfaceDetailTest, BumpMappingShadesLikeTheNormalMapDerivedFromItsHeights) {
  ImageRgba32f height = ImageRgba32f::filled(64, 64, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      const float u = float(x) / 64.0f, v = float(y) / 64.0f;
      height.at(x, y)[0] = 0.5f + 0.25f * std::sin(glm::two_pi<float>() * 2.0f * u) *
                                      std::cos(glm::two_pi<float>() * 3.0f * v);
    }
  }
  constexpr float kBump = 0.08f;
  auto bumped = render(panel(height, true, kBump));
  auto mapped = render(panel(normalMapFromHeight(height, kBump), false, 1.0f));
  auto flat = render(panel(ImageRgba32f::filled(1, 1, 0.5f, 0.5f, 1.0f, 1.0f), false, 1.0f));
  ASSERT_TRUE(bumped.ok() && mapped.ok() && flat.ok());
  float worst = 0.0f, lo = 1e9f, hi = -1e9f, bumpVersusFlat = 0.0f;
  for (uint32_t y = 8; y < kSize - 8; ++y) {  // inside the panel
    for (uint32_t x = 8; x < kSize - 8; ++x) {
      const float b = bumped->image.at(x, y)[0], n = mapped->image.at(x, y)[0];
      worst = std::max(worst, std::abs(b - n));
      lo = std::min(lo, b);
      hi = std::max(hi, b);
      bumpVersusFlat = std::max(bumpVersusFlat, std::abs(b - flat->image.at(x, y)[0]));
    }
  }
  EXPECT_NEAR(flat->image.at(32, 32)[0], kToLight.z, 1e-3f) << "a flat normal map leaves N alone";
  EXPECT_GT(hi - lo, 0.15f) << "the bumps shade visibly";
  EXPECT_GT(bumpVersusFlat, 0.08f);
  // Both take central differences a texel apart; they differ only in what is filtered
  // (heights, or normals already normalized) between texel centres.
  EXPECT_LT(worst, 0.005f) << "bump-mapped against normal-mapped (measured 0.001), Lambert radiance near 1";
}

TEST_F(SurfaceDetailTest, NormalMapTexelTiltsTheNormalInTheTangentFrame) {
  auto encoded = [](const glm::vec3& n) {
    return ImageRgba32f::filled(1, 1, 0.5f * n.x + 0.5f, 0.5f * n.y + 0.5f, 0.5f * n.z + 0.5f);
  };
  struct Case {
    glm::vec3 local;
    float scale, sign;
    glm::vec3 world;  // T = +X, N = +Z, B = sign (N x T) = sign +Y
  };
  const Case cases[] = {
      {{0.6f, 0.0f, 0.8f}, 1.0f, 1.0f, {0.6f, 0.0f, 0.8f}},
      {{0.0f, 0.6f, 0.8f}, 1.0f, 1.0f, {0.0f, 0.6f, 0.8f}},
      {{0.0f, 0.6f, 0.8f}, 1.0f, -1.0f, {0.0f, -0.6f, 0.8f}},
      {{0.6f, 0.0f, 0.8f}, 0.5f, 1.0f, glm::normalize(glm::vec3(0.3f, 0.0f, 0.8f))},
  };
  for (const Case& c : cases) {
    auto frame = render(panel(encoded(c.local), false, c.scale, c.sign));
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    // Half-float texels hold the encoding to about 1e-3.
    EXPECT_NEAR(frame->image.at(32, 32)[0], std::max(0.0f, glm::dot(glm::normalize(c.world), kToLight)),
                3e-3f)
        << "local (" << c.local.x << ", " << c.local.y << ", " << c.local.z << "), scale " << c.scale
        << ", sign " << c.sign;
  }
}

TEST_F(SurfaceDetailTest, ParallaxOcclusionAndReliefMatchTheTessellatedHeightField) {
  // One height field, D = 0.1 below a 2 x 2 panel (height 1 on the panel): tessellated and
  // displaced by D (height - 1) as the reference, then found along the view ray.
  constexpr float kDepth = 0.1f;
  ImageRgba32f height = ImageRgba32f::filled(64, 64, 0, 0, 0, 1);
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      height.at(x, y)[0] = 0.5f + 0.5f * std::sin(glm::two_pi<float>() * 2.0f * (x + 0.5f) / 64.0f) *
                                      std::sin(glm::two_pi<float>() * 2.0f * (y + 0.5f) / 64.0f);
    }
  }
  auto scene = [&](scene::Parallax parallax, scene::Displacement displacement) {
    scene::Scene result;
    scene::Material m;
    m.model = scene::ShadingModel::Classic;
    m.classic = {.ambient = 0.0f, .diffuse = 1.0f, .specular = 0.0f};
    m.heightTexture.texture = 0;
    m.parallax = parallax;
    m.displacement = displacement;
    m.displacementScale = kDepth;
    m.displacementBias = displacement == scene::Displacement::None ? 0.0f : -kDepth;
    m.displacementEdgePixels = 2.0f;
    m.bumpScale = kDepth / 2.0f;  // the same tilt per uv unit (the panel is 2 wide) for plain bump
    result.images.push_back(height);
    result.textures.push_back(scene::Texture{0});
    result.materials.push_back(m);
    scene::MeshBuilder builder(result);
    builder.quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0);
    builder.finish("panel");
    result.lights.push_back(test::directionalLight(-kToLight));
    return result;
  };
  static const CubeRgba32f black = test::uniformCube(8, glm::vec3(0.0f));
  const glm::vec3 eye = 2.6f * glm::vec3(0.0f, std::sin(0.6f), std::cos(0.6f));  // 34 degrees off the normal
  const math::ViewCamera camera = math::lookAtCamera(eye, glm::vec3(0.0f), 0.9f, 1.0f, 0.1f, 20.0f);
  auto draw = [&](scene::Parallax p, scene::Displacement d) {
    return renderLinear(scene(p, d), black, camera, kSize, kSize);
  };
  auto reference = draw(scene::Parallax::None, scene::Displacement::Tessellation);
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  // The interior: pixels whose ray meets the panel well inside its edges.
  auto meanDifference = [&](const ImageRgba32f& image) {
    double sum = 0.0;
    uint32_t count = 0;
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const glm::vec3 ray = test::pixelRay(camera, x, y, kSize, kSize);
        const glm::vec3 hit = camera.eye + ray * (-camera.eye.z / ray.z);
        if (std::abs(hit.x) > 0.7f || std::abs(hit.y) > 0.7f) continue;
        sum += std::abs(image.at(x, y)[0] - reference->image.at(x, y)[0]);
        ++count;
      }
    }
    EXPECT_GT(count, 800u);
    return sum / std::max(1u, count);
  };
  auto bump = draw(scene::Parallax::None, scene::Displacement::None);
  auto occlusion = draw(scene::Parallax::Occlusion, scene::Displacement::None);
  auto relief = draw(scene::Parallax::Relief, scene::Displacement::None);
  auto offset = draw(scene::Parallax::Offset, scene::Displacement::None);
  ASSERT_TRUE(bump.ok() && occlusion.ok() && relief.ok() && offset.ok());
  const double bumpError = meanDifference(bump->image), occlusionError = meanDifference(occlusion->image),
               reliefError = meanDifference(relief->image), offsetError = meanDifference(offset->image);
  // Measured: occlusion and relief 0.00017, offset 0.0029, bump (no shift) 0.0145, on a
  // Lambert term of about 0.9.
  EXPECT_LT(occlusionError, 0.002) << "parallax occlusion mapping";
  EXPECT_LT(reliefError, 0.002) << "relief mapping";
  EXPECT_LT(offsetError, bumpError) << "one parallax step already moves towards the reference";
  EXPECT_GT(bumpError, 0.005) << "without a shift the comparison must see the difference";
}

TEST_F(SurfaceDetailTest, AlphaMaskCoverageIsExactForAKnownMask) {
  // A 4 x 4 checker of alpha 0.2 / 0.9 (nearest filtering), cutoff 0.5, on a quad that fills
  // the view exactly: 16 x 16 pixels a texel, texel edges on pixel edges, so exactly half
  // of the 64 x 64 pixels are cut out. Under 4x MSAA with alpha to coverage the same.
  ImageRgba32f mask = ImageRgba32f::filled(4, 4, 1, 1, 1, 1);
  for (uint32_t y = 0; y < 4; ++y) {
    for (uint32_t x = 0; x < 4; ++x) mask.at(x, y)[3] = (x + y) % 2 == 0 ? 0.9f : 0.2f;
  }
  scene::Scene scene;
  scene::Material m;
  m.model = scene::ShadingModel::Classic;
  m.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 0.0f};
  m.emissive = glm::vec3(1.0f);
  m.alphaMode = scene::AlphaMode::Mask;
  m.baseColorTexture.texture = 0;
  scene.images.push_back(mask);
  scene.textures.push_back(
      scene::Texture{0, scene::Filter::Nearest, scene::Filter::Nearest, scene::Filter::Nearest});
  scene.materials.push_back(m);
  constexpr float kFov = 0.8f, kDistance = 3.0f;
  const float half = kDistance * std::tan(0.5f * kFov);
  scene::MeshBuilder builder(scene);
  builder.quad({-half, -half, 0}, {2 * half, 0, 0}, {0, 2 * half, 0}, 0);
  builder.finish("mask");
  static const CubeRgba32f black = test::uniformCube(8, glm::vec3(0.0f));
  const math::ViewCamera camera =
      math::lookAtCamera({0, 0, kDistance}, glm::vec3(0.0f), kFov, 1.0f, 0.1f, 20.0f);
  for (const uint32_t samples : {1u, passes::ForwardPass::kMsaaSamples}) {
    passes::ForwardSettings settings;
    settings.samples = samples;
    auto frame = renderLinear(scene, black, camera, kSize, kSize, settings);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    uint32_t kept = 0, partial = 0, wrong = 0;
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const float value = frame->image.at(x, y)[0];
        // Texel (x / 16, 3 - y / 16): the quad's v runs up the world, image rows down.
        const bool opaque = ((x / 16) + (3 - y / 16)) % 2 == 0;
        kept += value > 0.99f ? 1 : 0;
        partial += value > 0.01f && value <= 0.99f ? 1 : 0;
        wrong += (value > 0.5f) != opaque ? 1 : 0;
      }
    }
    EXPECT_EQ(kept, kSize * kSize / 2) << samples << " samples";
    EXPECT_EQ(partial, 0u) << samples << " samples: texel edges fall on pixel edges";
    EXPECT_EQ(wrong, 0u) << samples << " samples";
  }
}

TEST_F(SurfaceDetailTest, SpecularMapScalesTheSpecularTerm) {
  // Light and view both along the panel's normal: the Phong term is kS x map x intensity;
  // a metal/rough dielectric with no specular keeps exactly its Lambert term.
  auto panelWith = [&](const scene::Material& material) {
    scene::Scene scene;
    scene.images.push_back(ImageRgba32f::filled(1, 1, 1, 1, 1, 0.25f));
    scene.textures.push_back(scene::Texture{0});
    scene.materials.push_back(material);
    scene::MeshBuilder builder(scene);
    builder.quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0}, 0);
    builder.finish("panel");
    scene.lights.push_back(test::directionalLight(glm::vec3(0.0f, 0.0f, -1.0f), 2.0f));
    return scene;
  };
  static const CubeRgba32f black = test::uniformCube(8, glm::vec3(0.0f));
  const math::ViewCamera camera = math::lookAtCamera({0, 0, 3}, glm::vec3(0.0f), 0.5f, 1.0f, 0.1f, 20.0f);
  scene::Material phong;
  phong.model = scene::ShadingModel::Classic;
  phong.classic = {.ambient = 0.0f, .diffuse = 0.0f, .specular = 1.0f, .shininess = 32.0f};
  phong.specularFactor = 0.8f;
  phong.specularTexture.texture = 0;  // alpha 0.25
  auto frame = renderLinear(panelWith(phong), black, camera, 17, 17);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_NEAR(frame->image.at(8, 8)[0], 0.8f * 0.25f * 2.0f, 2e-3f) << "kS x factor x map alpha x intensity";

  scene::Material dielectric;
  dielectric.metallic = 0.0f;
  dielectric.roughness = 0.5f;
  dielectric.specularFactor = 0.0f;
  frame = renderLinear(panelWith(dielectric), black, camera, 17, 17);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_NEAR(frame->image.at(8, 8)[0], 2.0f / 3.14159265f, 2e-3f) << "base / pi x E x N.L, no specular lobe";
  dielectric.specularFactor = 1.0f;
  frame = renderLinear(panelWith(dielectric), black, camera, 17, 17);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_GT(frame->image.at(8, 8)[0], 2.0f / 3.14159265f + 0.01f) << "with the lobe, the highlight adds";
}

TEST_F(SurfaceDetailTest, SpecularColorTintsTheDielectricF0PerChannel) {
  // A black dielectric under a white sky only reflects: with specularColor c, channel i is
  // what a grey dielectric whose IOR gives f0 x c_i reflects (f0 = 0.04 at IOR 1.5).
  auto reflector = [](float ior, const glm::vec3& color) {
    scene::Scene scene;
    scene::Material m;
    m.baseColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 0.3f;
    m.ior = ior;
    m.specularColor = color;
    scene.materials.push_back(m);
    scene::MeshBuilder builder(scene);
    builder.quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0}, 0);
    builder.finish("panel");
    return scene;
  };
  static const CubeRgba32f white = test::uniformCube(8, glm::vec3(1.0f));
  const math::ViewCamera camera =
      math::lookAtCamera({0.0f, 1.2f, 3.0f}, glm::vec3(0.0f), 0.5f, 1.0f, 0.1f, 20.0f);
  const glm::vec3 tint(1.0f, 0.5f, 0.25f);
  auto tinted = renderLinear(reflector(1.5f, tint), white, camera, 17, 17);
  ASSERT_TRUE(tinted.ok()) << tinted.error().message;
  for (int c = 0; c < 3; ++c) {
    const float root = std::sqrt(0.04f * tint[c]);
    auto grey =
        renderLinear(reflector((1.0f + root) / (1.0f - root), glm::vec3(1.0f)), white, camera, 17, 17);
    ASSERT_TRUE(grey.ok()) << grey.error().message;
    EXPECT_NEAR(tinted->image.at(8, 8)[c], grey->image.at(8, 8)[c], 2e-3f * grey->image.at(8, 8)[c] + 1e-4f)
        << "channel " << c;
  }
  EXPECT_LT(tinted->image.at(8, 8)[2], 0.6f * tinted->image.at(8, 8)[0]) << "the tint shows";
  // The same tint from a specular colour texture (a linear texel here) and a white factor.
  scene::Scene textured = reflector(1.5f, glm::vec3(1.0f));
  textured.images.push_back(ImageRgba32f::filled(1, 1, tint.r, tint.g, tint.b));
  textured.textures.push_back(scene::Texture{0});
  textured.materials[0].specularColorTexture.texture = 0;
  auto mapped = renderLinear(textured, white, camera, 17, 17);
  ASSERT_TRUE(mapped.ok()) << mapped.error().message;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mapped->image.at(8, 8)[c], tinted->image.at(8, 8)[c], 1e-4f) << c;
}

}  // namespace
}  // namespace prism
