#include <gtest/gtest.h>

#include "prism_shader_registry.hpp"

namespace prism::shaders {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203;

TEST(ShaderRegistry, EmbedsEveryShaderAsSpirv) {
  for (const char* name : {"fill_pattern.comp", "triangle.vert", "triangle.frag"}) {
    const auto words = find(name);
    ASSERT_GT(words.size(), 5u) << name;
    EXPECT_EQ(words[0], kSpirvMagic) << name;
  }
}

TEST(ShaderRegistry, UnknownNameIsEmpty) { EXPECT_TRUE(find("no_such.comp").empty()); }

}  // namespace
}  // namespace prism::shaders
