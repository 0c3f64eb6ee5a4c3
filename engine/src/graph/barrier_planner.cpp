#include "graph/barrier_planner.hpp"

#include <algorithm>

namespace prism::graph::detail {
namespace {

constexpr VkAccessFlags2 kWriteAccessBits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

struct SubState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 writeStage = 0;  // last write (or layout transition)
  VkAccessFlags2 writeAccess = 0;
  VkPipelineStageFlags2 readStages = 0;     // reads since that write
  VkPipelineStageFlags2 visibleStages = 0;  // where the last write is already visible
  VkAccessFlags2 visibleAccess = 0;
  bool defined = false;  // holds content written this frame or brought in
};

// The combined use of one subresource by one pass.
struct PendingUse {
  uint32_t index;  // into the flat subresource arrays
  uint32_t resource;
  uint32_t mip, layer;
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
  VkImageLayout layout;
  bool writes;
};

struct Transition {
  VkPipelineStageFlags2 srcStage = 0, dstStage = 0;
  VkAccessFlags2 srcAccess = 0, dstAccess = 0;
  VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED, newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  bool operator==(const Transition&) const = default;
};

class Planner {
 public:
  Planner(const GraphState& graph, const GraphDevice& device, CompiledGraph& plan)
      : graph_(graph), device_(device), plan_(plan) {
    const size_t resourceCount = graph.resources.size();
    firstSub_.resize(resourceCount + 1);
    for (size_t r = 0; r < resourceCount; ++r) {
      firstSub_[r + 1] = firstSub_[r] + graph.resources[r].subresourceCount();
    }
    states_.resize(firstSub_.back());
    stamp_.assign(firstSub_.back(), kInvalidIndex);
    slot_.resize(firstSub_.back());
    initialized_.assign(resourceCount, 0);
    summaryStages_.assign(resourceCount, 0);
    summaryWrites_.assign(resourceCount, 0);
    predecessors_.resize(resourceCount);
  }

  void setPredecessors(uint32_t resource, const uint32_t* first, uint32_t count) {
    predecessors_[resource] = {first, count};
  }

  Status planPass(uint32_t order);
  void planExit();

 private:
  const ResourceRecord& resource(uint32_t r) const { return graph_.resources[r]; }
  void initialize(uint32_t r);
  bool transitionFor(const SubState& state, const PendingUse& use, Transition& out) const;
  void apply(SubState& state, const PendingUse& use, bool barrier) const;
  void emitImageBlocks(uint32_t resource, std::vector<std::pair<PendingUse, Transition>>& items);

  const GraphState& graph_;
  const GraphDevice& device_;
  CompiledGraph& plan_;
  std::vector<uint32_t> firstSub_;
  std::vector<SubState> states_;
  std::vector<uint32_t> stamp_;  // pass order that last gathered this subresource
  std::vector<uint32_t> slot_;   // its entry in pending_
  std::vector<char> initialized_;
  std::vector<VkPipelineStageFlags2> summaryStages_;  // every stage that used it
  std::vector<VkAccessFlags2> summaryWrites_;
  std::vector<std::pair<const uint32_t*, uint32_t>> predecessors_;
  std::vector<PendingUse> pending_;
  std::vector<std::pair<PendingUse, Transition>> transitions_;
  std::vector<ImageBarrierPlan> openBlocks_, nextBlocks_;  // scratch of emitImageBlocks
};

void Planner::initialize(uint32_t r) {
  if (initialized_[r]) return;
  initialized_[r] = 1;
  const ResourceRecord& record = resource(r);
  SubState initial;
  if (record.kind == ResourceKind::Imported) {
    const ResourceState entry = record.texture ? record.importedTexture.entry : record.importedBuffer.entry;
    initial.layout = record.texture ? entry.layout : VK_IMAGE_LAYOUT_UNDEFINED;
    // What the host did last is what Prism's first use must wait for.
    initial.writeStage = entry.stage;
    initial.writeAccess = entry.access & kWriteAccessBits;
    initial.visibleStages = entry.stage;
    initial.visibleAccess = entry.access & ~kWriteAccessBits;
    initial.defined = true;
  } else if (record.kind == ResourceKind::Persistent &&
             device_.persistentExists(record.name, record.textureDesc)) {
    initial.layout = kPersistentRestState.layout;
    initial.writeStage = kPersistentRestState.stage;
    initial.writeAccess = 0;  // the rest state is reached by a barrier that made writes visible
    initial.visibleStages = kPersistentRestState.stage;
    initial.visibleAccess = kPersistentRestState.access;
    initial.defined = true;
  } else {
    // Discarded content; wait for whoever used this memory before: earlier passes of this
    // graph, and with frames in flight whatever an earlier frame's graph did with it (its
    // commands come earlier in submission order).
    if (device_.framesOverlap()) {
      initial.writeStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
      initial.writeAccess = VK_ACCESS_2_MEMORY_WRITE_BIT;
    }
    const auto [first, count] = predecessors_[r];
    for (uint32_t i = 0; i < count; ++i) {
      initial.writeStage |= summaryStages_[first[i]];
      initial.writeAccess |= summaryWrites_[first[i]];
    }
  }
  std::fill(states_.begin() + firstSub_[r], states_.begin() + firstSub_[r + 1], initial);
}

bool Planner::transitionFor(const SubState& state, const PendingUse& use, Transition& out) const {
  const bool image = resource(use.resource).texture;
  const bool layoutChange = image && state.layout != use.layout;
  VkPipelineStageFlags2 waitFor = 0;
  if (layoutChange || use.writes) {
    // Transitions and writes wait for the last write and every read since.
    waitFor = state.writeStage | state.readStages;
    if (!layoutChange && waitFor == 0 && state.writeAccess == 0) return false;  // fresh memory
  } else {
    // A read waits for the last write, unless an earlier barrier already made it visible here.
    const bool visible = (use.stage & ~state.visibleStages) == 0 && (use.access & ~state.visibleAccess) == 0;
    if ((state.writeStage == 0 && state.writeAccess == 0) || visible) return false;
    waitFor = state.writeStage;
  }
  out = {waitFor,
         use.stage,
         state.writeAccess & kWriteAccessBits,
         use.access,
         image ? state.layout : VK_IMAGE_LAYOUT_UNDEFINED,
         image ? use.layout : VK_IMAGE_LAYOUT_UNDEFINED};
  return true;
}

void Planner::apply(SubState& state, const PendingUse& use, bool barrier) const {
  const bool layoutChange = resource(use.resource).texture && state.layout != use.layout;
  if (use.writes) {
    state.writeStage = use.stage;
    state.writeAccess = use.access & kWriteAccessBits;
    state.readStages = 0;
    state.visibleStages = 0;
    state.visibleAccess = 0;
    state.defined = true;
  } else if (layoutChange) {
    // The transition is a write that finished before this stage started.
    state.writeStage = use.stage;
    state.writeAccess = 0;
    state.readStages = use.stage;
    state.visibleStages = use.stage;
    state.visibleAccess = use.access;
  } else {
    // A barrier for this read waited for the last write's stages: reads there are now
    // ordered before this stage, which stands for them from here on (a later exit or
    // write waits for it alone, through the chain).
    if (barrier && (state.readStages & ~state.writeStage) == 0) {
      state.readStages = use.stage;
    } else {
      state.readStages |= use.stage;
    }
    if (barrier) {
      state.visibleStages |= use.stage;
      state.visibleAccess |= use.access;
    }
  }
  state.layout = resource(use.resource).texture ? use.layout : VK_IMAGE_LAYOUT_UNDEFINED;
}

// Turns per-subresource transitions of one resource into blocks: runs of layers per mip,
// then runs of mips with identical layer runs.
void Planner::emitImageBlocks(uint32_t r, std::vector<std::pair<PendingUse, Transition>>& items) {
  std::vector<ImageBarrierPlan>& open = openBlocks_;
  std::vector<ImageBarrierPlan>& next = nextBlocks_;
  open.clear();
  auto toPlan = [&](const PendingUse& use, const Transition& t, uint32_t layerCount) {
    return ImageBarrierPlan{r,          use.mip,     1,           use.layer,   layerCount, t.srcStage,
                            t.dstStage, t.srcAccess, t.dstAccess, t.oldLayout, t.newLayout};
  };
  auto sameBarrier = [](const ImageBarrierPlan& a, const ImageBarrierPlan& b) {
    return a.baseLayer == b.baseLayer && a.layerCount == b.layerCount && a.srcStage == b.srcStage &&
           a.dstStage == b.dstStage && a.srcAccess == b.srcAccess && a.dstAccess == b.dstAccess &&
           a.oldLayout == b.oldLayout && a.newLayout == b.newLayout;
  };
  size_t i = 0;
  while (i < items.size()) {
    const uint32_t mip = items[i].first.mip;
    next.clear();
    while (i < items.size() && items[i].first.mip == mip) {
      size_t end = i + 1;
      while (end < items.size() && items[end].first.mip == mip &&
             items[end].first.layer == items[end - 1].first.layer + 1 &&
             items[end].second == items[i].second) {
        ++end;
      }
      ImageBarrierPlan run = toPlan(items[i].first, items[i].second, uint32_t(end - i));
      auto match = std::find_if(open.begin(), open.end(), [&](const ImageBarrierPlan& block) {
        return block.baseMip + block.mipCount == mip && sameBarrier(block, run);
      });
      if (match != open.end()) {
        run.baseMip = match->baseMip;
        run.mipCount = match->mipCount + 1;
        open.erase(match);
      }
      next.push_back(run);
      i = end;
    }
    for (const ImageBarrierPlan& closed : open) plan_.imageBarriers.push_back(closed);
    std::swap(open, next);
  }
  for (const ImageBarrierPlan& closed : open) plan_.imageBarriers.push_back(closed);
}

Status Planner::planPass(uint32_t order) {
  PassPlan& passPlan = plan_.passes[order];
  const PassRecord& pass = graph_.passes[passPlan.pass];
  pending_.clear();

  // Gather: one combined use per subresource this pass touches.
  for (uint32_t a = pass.firstAccess; a < pass.firstAccess + pass.accessCount; ++a) {
    const AccessRecord& access = graph_.accesses[a];
    const AccessInfo& info = accessInfo(access.access);
    const ResourceRecord& record = resource(access.resource);
    initialize(access.resource);
    const uint32_t layers = record.texture ? record.textureDesc.layers : 1;
    for (uint32_t mip = access.range.baseMip; mip < access.range.baseMip + access.range.mipCount; ++mip) {
      for (uint32_t layer = access.range.baseLayer; layer < access.range.baseLayer + access.range.layerCount;
           ++layer) {
        const uint32_t index = firstSub_[access.resource] + mip * layers + layer;
        if (stamp_[index] == order) {
          PendingUse& use = pending_[slot_[index]];
          if (record.texture && use.layout != info.layout) {
            return Error{"pass '" + pass.name + "', resource '" + record.name + "' (" +
                         formatLocation(access.at) + "): mip " + std::to_string(mip) + " layer " +
                         std::to_string(layer) + " is used in two layouts in one pass"};
          }
          use.stage |= info.stage;
          use.access |= info.access;
          use.writes |= info.writes;
          continue;
        }
        stamp_[index] = order;
        slot_[index] = uint32_t(pending_.size());
        pending_.push_back(
            {index, access.resource, mip, layer, info.stage, info.access, info.layout, info.writes});
      }
    }
  }

  // Attachments: load/store from what the subresource holds and who reads it later.
  passPlan.attachments.first = uint32_t(plan_.attachments.size());
  for (uint32_t a = pass.firstAccess; a < pass.firstAccess + pass.accessCount; ++a) {
    const AccessRecord& access = graph_.accesses[a];
    if (access.attachment == AttachmentKind::None) continue;
    const ResourceRecord& record = resource(access.resource);
    const ResourcePlan& resourcePlan = plan_.resources[access.resource];
    bool defined = true;
    for (uint32_t layer = access.range.baseLayer; layer < access.range.baseLayer + access.range.layerCount;
         ++layer) {
      defined &=
          states_[firstSub_[access.resource] + access.range.baseMip * record.textureDesc.layers + layer]
              .defined;
    }
    AttachmentPlan attachment;
    attachment.resource = access.resource;
    attachment.range = access.range;
    attachment.depth = access.attachment == AttachmentKind::Depth;
    attachment.resolveSource = access.resolveSource;
    attachment.clear = access.clear;
    attachment.load = access.load == AttachmentLoad::Clear                 ? VK_ATTACHMENT_LOAD_OP_CLEAR
                      : access.load == AttachmentLoad::Preserve && defined ? VK_ATTACHMENT_LOAD_OP_LOAD
                                                                           : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    const bool usedLater = resourcePlan.lastPass > order || record.kind != ResourceKind::Transient;
    attachment.store = usedLater ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    plan_.attachments.push_back(attachment);
  }
  passPlan.attachments.count = uint32_t(plan_.attachments.size()) - passPlan.attachments.first;

  // Plan: transitions per subresource, in resource-major order.
  std::sort(pending_.begin(), pending_.end(),
            [](const PendingUse& a, const PendingUse& b) { return a.index < b.index; });
  passPlan.imageBarriers.first = uint32_t(plan_.imageBarriers.size());
  passPlan.bufferBarriers.first = uint32_t(plan_.bufferBarriers.size());
  size_t begin = 0;
  while (begin < pending_.size()) {
    const uint32_t r = pending_[begin].resource;
    size_t end = begin;
    transitions_.clear();
    while (end < pending_.size() && pending_[end].resource == r) {
      const PendingUse& use = pending_[end];
      SubState& state = states_[use.index];
      Transition transition;
      const bool barrier = transitionFor(state, use, transition);
      if (barrier) transitions_.push_back({use, transition});
      apply(state, use, barrier);
      summaryStages_[r] |= use.stage;
      summaryWrites_[r] |= use.access & kWriteAccessBits;
      ++end;
    }
    if (resource(r).texture) {
      emitImageBlocks(r, transitions_);
    } else if (!transitions_.empty()) {
      const Transition& t = transitions_.front().second;
      plan_.bufferBarriers.push_back({r, t.srcStage, t.dstStage, t.srcAccess, t.dstAccess});
    }
    begin = end;
  }
  passPlan.imageBarriers.count = uint32_t(plan_.imageBarriers.size()) - passPlan.imageBarriers.first;
  passPlan.bufferBarriers.count = uint32_t(plan_.bufferBarriers.size()) - passPlan.bufferBarriers.first;
  return {};
}

void Planner::planExit() {
  PassPlan& exit = plan_.exit;
  exit = {};
  exit.imageBarriers.first = uint32_t(plan_.imageBarriers.size());
  exit.bufferBarriers.first = uint32_t(plan_.bufferBarriers.size());
  for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
    const ResourceRecord& record = resource(r);
    if (record.kind == ResourceKind::Transient) continue;
    if (record.kind == ResourceKind::Persistent && !initialized_[r]) continue;  // culled
    ResourceState target = kPersistentRestState;
    if (record.kind == ResourceKind::Imported) {
      const bool texture = record.texture;
      const bool hasExit = texture ? record.importedTexture.hasExit : record.importedBuffer.hasExit;
      const ResourceState entry = texture ? record.importedTexture.entry : record.importedBuffer.entry;
      // No content came in and no exit was asked for: left as the last use left it (an
      // UNDEFINED exit would be invalid, VUID-VkImageMemoryBarrier2-newLayout-01198).
      if (texture && !hasExit && entry.layout == VK_IMAGE_LAYOUT_UNDEFINED) continue;
      target = hasExit ? (texture ? record.importedTexture.exit : record.importedBuffer.exit) : entry;
    }
    initialize(r);
    transitions_.clear();
    for (uint32_t index = firstSub_[r]; index < firstSub_[r + 1]; ++index) {
      const SubState& state = states_[index];
      const bool touched = stamp_[index] != kInvalidIndex;
      const bool layoutChange = record.texture && state.layout != target.layout;
      // The exit state is the host's view of Prism's last use: a write or reads it names
      // (its stage and access cover them) need no barrier.
      // So does a write an earlier barrier already made visible to the exit's stage and access.
      const bool writeNamed =
          (state.writeStage & ~target.stage) == 0 && (state.writeAccess & ~target.access) == 0;
      const bool writeSeen =
          (target.stage & ~state.visibleStages) == 0 && (target.access & ~state.visibleAccess) == 0;
      const bool needsOrdering = touched && ((state.writeAccess != 0 && !writeNamed && !writeSeen) ||
                                             (state.readStages & ~target.stage) != 0);
      if (!layoutChange && !needsOrdering) continue;
      const uint32_t local = index - firstSub_[r];
      const uint32_t layers = record.texture ? record.textureDesc.layers : 1;
      PendingUse where{index,         r,    local / layers, local % layers, target.stage, target.access,
                       target.layout, false};
      Transition t{state.writeStage | state.readStages,
                   target.stage,
                   state.writeAccess & kWriteAccessBits,
                   target.access,
                   record.texture ? state.layout : VK_IMAGE_LAYOUT_UNDEFINED,
                   record.texture ? target.layout : VK_IMAGE_LAYOUT_UNDEFINED};
      transitions_.push_back({where, t});
    }
    if (record.texture) {
      emitImageBlocks(r, transitions_);
    } else if (!transitions_.empty()) {
      const Transition& t = transitions_.front().second;
      plan_.bufferBarriers.push_back({r, t.srcStage, t.dstStage, t.srcAccess, t.dstAccess});
    }
  }
  exit.imageBarriers.count = uint32_t(plan_.imageBarriers.size()) - exit.imageBarriers.first;
  exit.bufferBarriers.count = uint32_t(plan_.bufferBarriers.size()) - exit.bufferBarriers.first;
}

}  // namespace

Status planBarriers(const GraphState& graph, const GraphDevice& device,
                    const std::vector<uint32_t>& transients, const PlacementResult& aliasing,
                    CompiledGraph& plan) {
  Planner planner(graph, device, plan);
  for (size_t i = 0; i < transients.size(); ++i) {
    const Span span = aliasing.predecessorSpans[i];
    planner.setPredecessors(transients[i], aliasing.predecessors.data() + span.first, span.count);
  }
  for (uint32_t order = 0; order < plan.passes.size(); ++order) {
    if (Status status = planner.planPass(order); !status) return status;
  }
  planner.planExit();
  return {};
}

}  // namespace prism::graph::detail
