// The frame graph's declarations as flat arrays (indices, never pointers into growing
// vectors), plus the compiled plan.
#pragma once

#include <memory>
#include <source_location>
#include <string>
#include <vector>

#include "prism/graph/frame_graph.hpp"
#include "prism/result.hpp"

namespace prism::graph::detail {

struct ResourceRecord {
  std::string name;
  ResourceKind kind = ResourceKind::Transient;
  bool texture = true;
  TextureDesc textureDesc;
  BufferDesc bufferDesc;
  ImportedTexture importedTexture;  // kind == Imported && texture
  ImportedBuffer importedBuffer;    // kind == Imported && !texture
  uint32_t latestNode = kInvalidIndex;
  std::source_location declaredAt;

  uint32_t subresourceCount() const { return texture ? textureDesc.mipLevels * textureDesc.layers : 1; }
  bool readOnly() const {
    return kind == ResourceKind::Imported && (texture ? importedTexture.readOnly : importedBuffer.readOnly);
  }
};

// One version of a resource. Version 0 is what exists before any pass writes it.
struct VersionNode {
  uint32_t resource = kInvalidIndex;
  uint32_t version = 0;
  uint32_t writer = kInvalidIndex;  // pass that produced it
};

enum class AttachmentKind : uint8_t { None, Color, Depth, Resolve };

struct AccessRecord {
  uint32_t resource = kInvalidIndex;
  uint32_t input = kInvalidIndex;   // version read (for a write: the version it builds on)
  uint32_t output = kInvalidIndex;  // version written, or kInvalidIndex for a read
  Access access = Access::Count;
  Subresource range;  // resolved, never kAll
  AttachmentKind attachment = AttachmentKind::None;
  AttachmentLoad load = AttachmentLoad::Preserve;
  VkClearValue clear{};
  uint32_t resolveSource = kInvalidIndex;  // Resolve: the multisampled colour attachment's resource
  std::source_location at;
};

struct PassRecord {
  std::string name;
  std::unique_ptr<PassNodeBase> node;
  bool sideEffect = false;
  uint32_t viewMask = 0;
  uint32_t firstAccess = 0;  // accesses of a pass are contiguous in GraphState::accesses
  uint32_t accessCount = 0;
  std::source_location declaredAt;
};

struct GraphState {
  std::string passPrefix;  // FrameGraph::setPassPrefix
  std::vector<PassRecord> passes;
  std::vector<ResourceRecord> resources;
  std::vector<VersionNode> nodes;
  std::vector<AccessRecord> accesses;
  std::vector<std::string> errors;  // declaration errors, reported by compile
  CompiledGraph compiled;
  bool compiledOk = false;

  uint32_t addResource(ResourceRecord record);
  void addError(std::string_view pass, std::string_view resource, const std::source_location& at,
                const std::string& problem);
  std::string where(const std::source_location& at) const;
};

// "file.cpp:42"
std::string formatLocation(const std::source_location& at);

}  // namespace prism::graph::detail
