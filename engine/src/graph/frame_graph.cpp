// Declaration: passes, resources, versions, accesses; misuse caught as it is declared.
#include "prism/graph/frame_graph.hpp"

#include <algorithm>
#include <filesystem>

#include "graph/graph_state.hpp"
#include "math/mip_levels.hpp"

namespace prism::graph {

TextureDesc TextureDesc::image2D(VkFormat format, uint32_t width, uint32_t height, uint32_t mips) {
  return {TextureType::Tex2D, format, width, height, 1, mips, 1};
}

uint32_t TextureDesc::fullMipCount(uint32_t largestExtent) { return math::fullMipCount(largestExtent); }

TextureDesc TextureDesc::multisampled2D(VkFormat format, uint32_t width, uint32_t height, uint32_t samples) {
  TextureDesc desc = image2D(format, width, height);
  desc.samples = samples;
  return desc;
}

TextureDesc TextureDesc::cube(VkFormat format, uint32_t size, uint32_t mips) {
  return {TextureType::Cube, format, size, size, 1, mips, 6};
}

namespace detail {

std::string formatLocation(const std::source_location& at) {
  return std::filesystem::path(at.file_name()).filename().string() + ":" + std::to_string(at.line());
}

uint32_t GraphState::addResource(ResourceRecord record) {
  const auto resource = uint32_t(resources.size());
  record.latestNode = uint32_t(nodes.size());
  nodes.push_back({resource, 0, kInvalidIndex});
  resources.push_back(std::move(record));
  return resource;
}

void GraphState::addError(std::string_view pass, std::string_view resource, const std::source_location& at,
                          const std::string& problem) {
  std::string message;
  if (!pass.empty()) message += "pass '" + std::string(pass) + "'";
  if (!resource.empty())
    message += std::string(message.empty() ? "" : ", ") + "resource '" + std::string(resource) + "'";
  message += " (" + formatLocation(at) + "): " + problem;
  errors.push_back(std::move(message));
}

namespace {

std::string describeRange(const Subresource& range) {
  return "mips " + std::to_string(range.baseMip) + "+" + std::to_string(range.mipCount) + ", layers " +
         std::to_string(range.baseLayer) + "+" + std::to_string(range.layerCount);
}

bool validTextureDesc(const TextureDesc& desc, std::string& why) {
  if (desc.width == 0 || desc.height == 0 || desc.depth == 0 || desc.mipLevels == 0 || desc.layers == 0) {
    why = "extent, mip count and layer count must all be at least 1";
    return false;
  }
  const uint32_t largest =
      std::max({desc.width, desc.height, desc.type == TextureType::Tex3D ? desc.depth : 1u});
  const uint32_t fullChain = TextureDesc::fullMipCount(largest);
  if (desc.mipLevels > fullChain) {
    why = std::to_string(desc.mipLevels) + " mips, but " + std::to_string(largest) + " texels allow " +
          std::to_string(fullChain);
    return false;
  }
  if (desc.type == TextureType::Cube && (desc.layers % 6 != 0 || desc.width != desc.height)) {
    why = "a cube needs square faces and a multiple of 6 layers";
    return false;
  }
  if (desc.type == TextureType::Tex3D && desc.layers != 1) {
    why = "a 3D texture has one layer";
    return false;
  }
  if (desc.samples == 0 || desc.samples > 64 || (desc.samples & (desc.samples - 1)) != 0) {
    why = std::to_string(desc.samples) + " samples: expected a power of two from 1 to 64";
    return false;
  }
  if (desc.samples > 1 && (desc.type != TextureType::Tex2D || desc.mipLevels != 1 || desc.layers != 1)) {
    why = "a multisampled texture is 2D with one mip and one layer";
    return false;
  }
  return true;
}

Texture importTexture(GraphState& graph, std::string_view name, const ImportedTexture& texture,
                      const std::source_location& at) {
  std::string why;
  if (texture.image == VK_NULL_HANDLE || !validTextureDesc(texture.desc, why)) {
    graph.addError(
        "", name, at,
        texture.image == VK_NULL_HANDLE ? "imported image is null" : "bad texture description: " + why);
    return {};
  }
  ResourceRecord record;
  record.name = name;
  record.kind = ResourceKind::Imported;
  record.textureDesc = texture.desc;
  record.importedTexture = texture;
  record.declaredAt = at;
  return {graph.resources[graph.addResource(std::move(record))].latestNode};
}

Buffer importBuffer(GraphState& graph, std::string_view name, const ImportedBuffer& buffer,
                    const std::source_location& at) {
  if (buffer.buffer == VK_NULL_HANDLE || buffer.desc.size == 0) {
    graph.addError("", name, at, "imported buffer is null or empty");
    return {};
  }
  ResourceRecord record;
  record.name = name;
  record.kind = ResourceKind::Imported;
  record.texture = false;
  record.bufferDesc = buffer.desc;
  record.importedBuffer = buffer;
  record.declaredAt = at;
  return {graph.resources[graph.addResource(std::move(record))].latestNode};
}

// Adds one access of `pass` to the node behind `handle`; returns the new node for writes.
uint32_t declareAccess(GraphState& graph, uint32_t pass, uint32_t node, bool texture, Access access,
                       Subresource range, AttachmentKind attachment, const std::source_location& at) {
  const std::string& passName = graph.passes[pass].name;
  if (node >= graph.nodes.size()) {
    graph.addError(passName, "", at, "invalid handle (never created or imported)");
    return kInvalidIndex;
  }
  const uint32_t resourceIndex = graph.nodes[node].resource;
  ResourceRecord& resource = graph.resources[resourceIndex];
  const AccessInfo& info = accessInfo(access);
  if (resource.texture != texture) {
    graph.addError(passName, resource.name, at,
                   "handle is not a " + std::string(texture ? "texture" : "buffer"));
    return kInvalidIndex;
  }
  if (texture ? !info.forImages : !info.forBuffers) {
    graph.addError(passName, resource.name, at,
                   std::string(info.name) + " is not an access for a " + (texture ? "texture" : "buffer"));
    return kInvalidIndex;
  }
  if (node != resource.latestNode) {
    graph.addError(passName, resource.name, at,
                   "stale handle: version " + std::to_string(graph.nodes[node].version) +
                       " used after version " + std::to_string(graph.nodes[resource.latestNode].version) +
                       " was written (use the handle the last write returned)");
    return kInvalidIndex;
  }
  if (texture) {
    const TextureDesc& desc = resource.textureDesc;
    if (range.mipCount == Subresource::kAll)
      range.mipCount = desc.mipLevels > range.baseMip ? desc.mipLevels - range.baseMip : 0;
    if (range.layerCount == Subresource::kAll)
      range.layerCount = desc.layers > range.baseLayer ? desc.layers - range.baseLayer : 0;
    // Written so that no sum can wrap around.
    const bool mipsInside =
        range.baseMip < desc.mipLevels && range.mipCount - 1 < desc.mipLevels - range.baseMip;
    const bool layersInside =
        range.baseLayer < desc.layers && range.layerCount - 1 < desc.layers - range.baseLayer;
    if (!mipsInside || !layersInside) {
      graph.addError(passName, resource.name, at,
                     "subresource out of range: " + describeRange(range) + " of a texture with " +
                         std::to_string(desc.mipLevels) + " mips and " + std::to_string(desc.layers) +
                         " layers");
      return kInvalidIndex;
    }
  } else {
    range = {0, 1, 0, 1};
  }
  if (info.writes && resource.readOnly()) {
    graph.addError(passName, resource.name, at,
                   std::string(info.name) + " writes a resource imported read-only");
    return kInvalidIndex;
  }
  // Reading what nobody wrote: transients start undefined. Imported and persistent
  // resources come with content.
  const bool written = graph.nodes[node].writer != kInvalidIndex;
  if (!info.writes && !written && resource.kind == ResourceKind::Transient) {
    graph.addError(passName, resource.name, at,
                   std::string(info.name) + " reads a resource no pass has written");
    return kInvalidIndex;
  }

  AccessRecord record;
  record.resource = resourceIndex;
  record.input = node;
  record.access = access;
  record.range = range;
  record.attachment = attachment;
  record.at = at;
  if (info.writes) {
    record.output = uint32_t(graph.nodes.size());
    graph.nodes.push_back({resourceIndex, graph.nodes[node].version + 1, pass});
    resource.latestNode = record.output;
  }
  graph.accesses.push_back(record);
  graph.passes[pass].accessCount++;
  return info.writes ? record.output : node;
}

}  // namespace
}  // namespace detail

using detail::AttachmentKind;
using detail::GraphState;
using detail::ResourceRecord;

namespace detail {

Texture createTexture(GraphState& graph, std::string_view owner, std::string_view name,
                      const TextureDesc& desc, const std::source_location& at) {
  std::string why;
  if (!validTextureDesc(desc, why)) {
    graph.addError(owner, name, at, "bad texture description: " + why);
    return {};
  }
  ResourceRecord record;
  record.name = name;
  record.textureDesc = desc;
  record.declaredAt = at;
  return {graph.resources[graph.addResource(std::move(record))].latestNode};
}

Buffer createBuffer(GraphState& graph, std::string_view owner, std::string_view name, const BufferDesc& desc,
                    const std::source_location& at) {
  if (desc.size == 0) {
    graph.addError(owner, name, at, "bad buffer description: size is 0");
    return {};
  }
  ResourceRecord record;
  record.name = name;
  record.texture = false;
  record.bufferDesc = desc;
  record.declaredAt = at;
  return {graph.resources[graph.addResource(std::move(record))].latestNode};
}

}  // namespace detail

Texture Builder::create(std::string_view name, const TextureDesc& desc, Location at) {
  return detail::createTexture(graph_, graph_.passes[pass_].name, name, desc, at);
}

Buffer Builder::create(std::string_view name, const BufferDesc& desc, Location at) {
  return detail::createBuffer(graph_, graph_.passes[pass_].name, name, desc, at);
}

Texture FrameGraph::create(std::string_view name, const TextureDesc& desc, std::source_location at) {
  return detail::createTexture(*state_, "", name, desc, at);
}

Buffer FrameGraph::create(std::string_view name, const BufferDesc& desc, std::source_location at) {
  return detail::createBuffer(*state_, "", name, desc, at);
}

namespace {
Texture createPersistent(GraphState& graph, std::string_view passName, std::string_view name,
                         const TextureDesc& desc, const std::source_location& at) {
  for (const ResourceRecord& existing : graph.resources) {
    if (existing.kind == ResourceKind::Persistent && existing.name == name) {
      graph.addError(passName, name, at, "persistent texture declared twice in one frame");
      return {};
    }
  }
  Texture texture = detail::createTexture(graph, passName, name, desc, at);
  if (texture.valid()) graph.resources.back().kind = ResourceKind::Persistent;
  return texture;
}
}  // namespace

Texture Builder::persistent(std::string_view name, const TextureDesc& desc, Location at) {
  return createPersistent(graph_, graph_.passes[pass_].name, name, desc, at);
}

Texture FrameGraph::persistent(std::string_view name, const TextureDesc& desc, std::source_location at) {
  return createPersistent(*state_, "", name, desc, at);
}

// read() takes only reading accesses and write() only writing ones, so the returned
// handle's version is never a surprise.
bool Builder::accessMatches(Access access, bool write, const Location& at) {
  if (accessInfo(access).writes == write) return true;
  graph_.addError(
      graph_.passes[pass_].name, "", at,
      std::string(accessInfo(access).name) + (write ? " only reads: use read()" : " writes: use write()"));
  return false;
}

Texture Builder::read(Texture texture, Access access, Subresource range, Location at) {
  if (!accessMatches(access, false, at)) return {};
  return {detail::declareAccess(graph_, pass_, texture.node, true, access, range, AttachmentKind::None, at)};
}

Texture Builder::write(Texture texture, Access access, Subresource range, Location at) {
  if (!accessMatches(access, true, at)) return {};
  return {detail::declareAccess(graph_, pass_, texture.node, true, access, range, AttachmentKind::None, at)};
}

Buffer Builder::read(Buffer buffer, Access access, Location at) {
  if (!accessMatches(access, false, at)) return {};
  return {detail::declareAccess(graph_, pass_, buffer.node, false, access, {}, AttachmentKind::None, at)};
}

Buffer Builder::write(Buffer buffer, Access access, Location at) {
  if (!accessMatches(access, true, at)) return {};
  return {detail::declareAccess(graph_, pass_, buffer.node, false, access, {}, AttachmentKind::None, at)};
}

Texture Builder::attachment(Texture texture, bool depth, AttachmentLoad load, VkClearValue clear,
                            Subresource range, const Location& at) {
  const uint32_t node = detail::declareAccess(
      graph_, pass_, texture.node, true, depth ? Access::DepthAttachmentWrite : Access::ColorAttachmentWrite,
      range, depth ? AttachmentKind::Depth : AttachmentKind::Color, at);
  if (node == kInvalidIndex) return {};
  detail::AccessRecord& record = graph_.accesses.back();
  record.load = load;
  record.clear = clear;
  if (record.range.mipCount != 1) {
    graph_.addError(graph_.passes[pass_].name, graph_.resources[record.resource].name, at,
                    "an attachment is one mip");
  }
  const uint32_t samples = graph_.resources[record.resource].textureDesc.samples;
  for (uint32_t a = graph_.passes[pass_].firstAccess; a + 1 < graph_.accesses.size(); ++a) {
    const detail::AccessRecord& other = graph_.accesses[a];
    if ((other.attachment == AttachmentKind::Color || other.attachment == AttachmentKind::Depth) &&
        graph_.resources[other.resource].textureDesc.samples != samples) {
      graph_.addError(graph_.passes[pass_].name, graph_.resources[record.resource].name, at,
                      std::to_string(samples) + " samples, but attachment '" +
                          graph_.resources[other.resource].name + "' has " +
                          std::to_string(graph_.resources[other.resource].textureDesc.samples));
      break;
    }
  }
  return {node};
}

Texture Builder::colorAttachment(Texture texture, ColorAttachment attachment, Subresource range,
                                 Location at) {
  VkClearValue clear{};
  clear.color = attachment.clear;
  return this->attachment(texture, false, attachment.load, clear, range, at);
}

Texture Builder::resolveAttachment(Texture multisampled, Texture target, Location at) {
  const std::string& passName = graph_.passes[pass_].name;
  uint32_t source = kInvalidIndex;
  for (uint32_t a = graph_.passes[pass_].firstAccess; a < graph_.accesses.size(); ++a) {
    const detail::AccessRecord& access = graph_.accesses[a];
    if (access.attachment == AttachmentKind::Color && access.output == multisampled.node)
      source = access.resource;
  }
  if (source == kInvalidIndex) {
    graph_.addError(passName, "", at,
                    "resolve source is not a colour attachment of this pass (declare it first)");
    return {};
  }
  const uint32_t node = detail::declareAccess(graph_, pass_, target.node, true, Access::ColorAttachmentWrite,
                                              Subresource::mip(0), AttachmentKind::Resolve, at);
  if (node == kInvalidIndex) return {};
  detail::AccessRecord& record = graph_.accesses.back();
  record.resolveSource = source;
  record.load = AttachmentLoad::Discard;
  const TextureDesc& from = graph_.resources[source].textureDesc;
  const TextureDesc& to = graph_.resources[record.resource].textureDesc;
  if (from.samples < 2 || to.samples != 1 || from.format != to.format || from.width != to.width ||
      from.height != to.height) {
    graph_.addError(passName, graph_.resources[record.resource].name, at,
                    "a resolve goes from a multisampled attachment to a single-sampled texture of the same "
                    "format and size");
  }
  return {node};
}

Texture Builder::depthAttachment(Texture texture, DepthAttachment attachment, Subresource range,
                                 Location at) {
  VkClearValue clear{};
  clear.depthStencil = {attachment.clearDepth, 0};
  return this->attachment(texture, true, attachment.load, clear, range, at);
}

void Builder::sideEffect() { graph_.passes[pass_].sideEffect = true; }

void Builder::multiview(uint32_t viewMask) { graph_.passes[pass_].viewMask = viewMask; }

void Builder::fail(std::string_view problem, Location at) {
  graph_.addError(graph_.passes[pass_].name, "", at, std::string(problem));
}

FrameGraph::FrameGraph() : state_(std::make_unique<GraphState>()) {}
FrameGraph::~FrameGraph() = default;
FrameGraph::FrameGraph(FrameGraph&&) noexcept = default;
FrameGraph& FrameGraph::operator=(FrameGraph&&) noexcept = default;

Builder FrameGraph::beginPass(std::string_view name, std::unique_ptr<detail::PassNodeBase> node,
                              std::source_location at) {
  GraphState& graph = *state_;
  graph.compiledOk = false;
  detail::PassRecord pass;
  pass.name = graph.passPrefix;
  pass.name += name;
  pass.node = std::move(node);
  pass.firstAccess = uint32_t(graph.accesses.size());
  pass.declaredAt = at;
  graph.passes.push_back(std::move(pass));
  return Builder(graph, uint32_t(graph.passes.size() - 1));
}

Texture FrameGraph::importTexture(std::string_view name, const ImportedTexture& texture,
                                  std::source_location at) {
  return detail::importTexture(*state_, name, texture, at);
}

Buffer FrameGraph::importBuffer(std::string_view name, const ImportedBuffer& buffer,
                                std::source_location at) {
  return detail::importBuffer(*state_, name, buffer, at);
}

Texture Builder::importTexture(std::string_view name, const ImportedTexture& texture, Location at) {
  return detail::importTexture(graph_, name, texture, at);
}

Buffer Builder::importBuffer(std::string_view name, const ImportedBuffer& buffer, Location at) {
  return detail::importBuffer(graph_, name, buffer, at);
}

const CompiledGraph& FrameGraph::compiled() const { return state_->compiled; }

void FrameGraph::reset() {
  GraphState& graph = *state_;
  graph.passes.clear();
  graph.resources.clear();
  graph.nodes.clear();
  graph.accesses.clear();
  graph.errors.clear();
  graph.compiledOk = false;
  graph.passPrefix.clear();
}

void FrameGraph::setPassPrefix(std::string_view prefix) { state_->passPrefix = prefix; }

uint32_t FrameGraph::passCount() const { return uint32_t(state_->passes.size()); }
uint32_t FrameGraph::resourceCount() const { return uint32_t(state_->resources.size()); }
std::string_view FrameGraph::passName(uint32_t pass) const {
  return pass < state_->passes.size() ? std::string_view(state_->passes[pass].name) : std::string_view();
}
std::string_view FrameGraph::resourceName(uint32_t resource) const {
  return resource < state_->resources.size() ? std::string_view(state_->resources[resource].name)
                                             : std::string_view();
}
TextureDesc FrameGraph::textureDesc(Texture texture) const {
  const uint32_t r = resourceOf(texture);
  return r == kInvalidIndex ? TextureDesc{} : state_->resources[r].textureDesc;
}

uint32_t FrameGraph::resourceOf(Texture texture) const {
  return texture.node < state_->nodes.size() ? state_->nodes[texture.node].resource : kInvalidIndex;
}
uint32_t FrameGraph::resourceOf(Buffer buffer) const {
  return buffer.node < state_->nodes.size() ? state_->nodes[buffer.node].resource : kInvalidIndex;
}

}  // namespace prism::graph
