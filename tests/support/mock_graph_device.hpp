// A GraphDevice without a GPU: memory sizes from texel counts (256-byte aligned), every
// format feature except storage on sRGB formats (as on real devices).
#pragma once

#include <set>
#include <string>

#include "prism/graph/frame_graph.hpp"

namespace prism::test {

class MockGraphDevice : public graph::GraphDevice {
 public:
  VkMemoryRequirements imageRequirements(const graph::TextureDesc& desc, VkImageUsageFlags) const override;
  VkMemoryRequirements bufferRequirements(const graph::BufferDesc& desc, VkBufferUsageFlags) const override;
  VkFormatFeatureFlags formatFeatures(VkFormat format) const override;
  bool persistentExists(std::string_view name, const graph::TextureDesc&) const override {
    return persistent.count(std::string(name)) > 0;
  }
  std::set<std::string> persistent;  // names that "survive from an earlier frame"
};

}  // namespace prism::test
