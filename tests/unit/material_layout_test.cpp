// GpuMaterial (C++) and shaders/common/material.glsl's Material (GLSL) are one layout:
// every member by name, in order, at the same byte offset, as the compiled shaders
// declare it (read from their SPIR-V: OpMemberName and the Offset decorations of the
// uniform block's struct).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "prism/passes/scene_view.hpp"
#include "prism_shader_registry.hpp"

namespace prism {
namespace {

using Layout = std::vector<std::pair<std::string, uint32_t>>;  // member name, byte offset

#define PRISM_MEMBER(name) \
  { #name, uint32_t(offsetof(GpuMaterial, name)) }
const Layout kCppLayout = {PRISM_MEMBER(baseColor),
                           PRISM_MEMBER(emissive),
                           PRISM_MEMBER(params),
                           PRISM_MEMBER(baseTransform),
                           PRISM_MEMBER(emissiveTransform),
                           PRISM_MEMBER(metalRoughTransform),
                           PRISM_MEMBER(occlusionTransform),
                           PRISM_MEMBER(rotations),
                           PRISM_MEMBER(transmission),
                           PRISM_MEMBER(attenuation),
                           PRISM_MEMBER(classic0),
                           PRISM_MEMBER(classic1),
                           PRISM_MEMBER(normalTransform),
                           PRISM_MEMBER(heightTransform),
                           PRISM_MEMBER(detail),
                           PRISM_MEMBER(displacement),
                           PRISM_MEMBER(alpha),
                           PRISM_MEMBER(specularTransform),
                           PRISM_MEMBER(proceduralA),
                           PRISM_MEMBER(proceduralB),
                           PRISM_MEMBER(volumeScale),
                           PRISM_MEMBER(volumeOffset),
                           PRISM_MEMBER(lightMapTransform),
                           PRISM_MEMBER(lightMap),
                           PRISM_MEMBER(specularColor),
                           PRISM_MEMBER(specularColorTransform), PRISM_MEMBER(transmissionTransform),
                           PRISM_MEMBER(thicknessTransform),     PRISM_MEMBER(transmissionMaps)};
#undef PRISM_MEMBER

std::string literal(std::span<const uint32_t> words) {
  std::string text(words.size() * 4, '\0');
  std::memcpy(text.data(), words.data(), text.size());
  return text.c_str();
}

// The members of the struct named `structName` that carries Offset decorations (the one
// laid out in a block), in member order.
Layout spirvLayout(std::span<const uint32_t> spirv, const std::string& structName) {
  constexpr uint32_t kOpName = 5, kOpMemberName = 6, kOpMemberDecorate = 72, kDecorationOffset = 35;
  std::map<uint32_t, std::string> names;
  std::map<uint32_t, std::map<uint32_t, std::string>> memberNames;
  std::map<uint32_t, std::map<uint32_t, uint32_t>> offsets;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t op = spirv[i] & 0xffff, count = spirv[i] >> 16;
    if (count == 0 || i + count > spirv.size()) break;
    const auto operands = spirv.subspan(i + 1, count - 1);
    if (op == kOpName) names[operands[0]] = literal(operands.subspan(1));
    if (op == kOpMemberName) memberNames[operands[0]][operands[1]] = literal(operands.subspan(2));
    if (op == kOpMemberDecorate && operands[2] == kDecorationOffset)
      offsets[operands[0]][operands[1]] = operands[3];
    i += count;
  }
  for (const auto& [id, name] : names) {
    if (name != structName || offsets[id].empty()) continue;
    Layout layout;
    for (const auto& [member, memberName] : memberNames[id])
      layout.push_back({memberName, offsets[id][member]});
    return layout;
  }
  return {};
}

TEST(MaterialLayout, GlslMaterialMatchesGpuMaterialMemberByMember) {
  for (const char* shader : {"forward.frag", "forward_parallax.frag", "capture.frag"}) {
    const Layout glsl = spirvLayout(shaders::find(shader), "Material");
    ASSERT_EQ(glsl.size(), kCppLayout.size())
        << shader << ": GLSL Material has " << glsl.size() << " members";
    for (size_t m = 0; m < glsl.size(); ++m) {
      EXPECT_EQ(glsl[m].first, kCppLayout[m].first) << shader << " member " << m;
      EXPECT_EQ(glsl[m].second, kCppLayout[m].second) << shader << " member " << glsl[m].first;
    }
  }
  EXPECT_EQ(kCppLayout.back().second + sizeof(glm::vec4), sizeof(GpuMaterial)) << "no member left out";
}

TEST(MaterialLayout, ReaderFindsNothingInAShaderWithoutMaterials) {
  EXPECT_TRUE(spirvLayout(shaders::find("fill_pattern.comp"), "Material").empty());
}

}  // namespace
}  // namespace prism
