// The barrier planner against an independent hazard oracle written for this test: random
// graphs of passes reading and writing random subresource ranges of buffers and images,
// in random layouts (one queue), compiled, then every access replayed in order on a plain
// per-subresource simulation of Vulkan's rules. Each hazard must be covered by the plan's
// barriers (their stages, accesses and layouts), and no barrier may cover no hazard.
//
// The model, per subresource: its layout; the last write and the reads since, each with
// the stages ordered after it (a barrier whose first scope reaches a use, directly or
// through an earlier barrier's second scope, orders its second scope after it); and for
// the last write whether it was made available (a barrier whose first scope covers its
// stage and access) and to which stages and accesses it is visible (the second scopes of
// barriers after it was available). A layout transition is itself a write, visible to
// its barrier's second scope. Stages and accesses are compared bit for bit with
// ALL_COMMANDS, ALL_TRANSFER, MEMORY_* and SHADER_* expanded.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mock_graph_device.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

using Stages = VkPipelineStageFlags2;
using Accesses = VkAccessFlags2;

Stages expandStages(Stages stages) {
  if (stages & VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT) return ~Stages(0);
  if (stages & VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT)
    stages |= VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_RESOLVE_BIT |
              VK_PIPELINE_STAGE_2_CLEAR_BIT;
  return stages;
}

constexpr Accesses kReads = VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                            VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT |
                            VK_ACCESS_2_INPUT_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT |
                            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
                            VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT |
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr Accesses kWrites = VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT |
                             VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;

Accesses expandAccesses(Accesses accesses) {
  if (accesses & VK_ACCESS_2_MEMORY_READ_BIT) accesses |= kReads;
  if (accesses & VK_ACCESS_2_MEMORY_WRITE_BIT) accesses |= kWrites;
  if (accesses & VK_ACCESS_2_SHADER_READ_BIT)
    accesses |= VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                VK_ACCESS_2_UNIFORM_READ_BIT;
  if (accesses & VK_ACCESS_2_SHADER_WRITE_BIT) accesses |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  return accesses;
}

bool covers(Stages have, Stages need) { return (expandStages(have) & need) == need; }
bool coversAccess(Accesses have, Accesses need) { return (expandAccesses(have) & need) == need; }
bool reaches(Stages scope, Stages stages) { return (expandStages(scope) & expandStages(stages)) != 0; }

struct Use {
  Stages stage = 0;
  Accesses access = 0;
  Stages orderedAfter = 0;  // stages that run after this use
};

struct Sub {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  bool written = false;
  Use write;
  bool available = false;
  std::vector<std::pair<Stages, Accesses>> visible;
  std::vector<Use> reads;  // since the last write
};

struct Barrier {
  Stages srcStage, dstStage;
  Accesses srcAccess, dstAccess;
  VkImageLayout oldLayout, newLayout;  // UNDEFINED both for buffers
};

struct AccessRecord {
  uint32_t resource;
  Subresource range;  // resolved (no kAll)
  Access access;
};

// Whether `access` at (stage, access, layout) would be safe on `sub` now; why not, if not.
// `exit`: the exit state, the host's view of Prism's last use: a use it names itself
// (its stage and access cover it) needs nothing; any other must be ordered before it.
std::string hazard(const Sub& sub, Stages stage, Accesses access, VkImageLayout layout, bool writes,
                   bool image, bool exit = false) {
  if (image && sub.layout != layout)
    return "in layout " + std::to_string(sub.layout) + ", used as " + std::to_string(layout);
  // (A read needs only its stage named: what waits on the exit stage waits on it.)
  const auto named = [&](const Use& use) {
    return exit && covers(stage, use.stage) &&
           (use.access == 0 || !(use.access & kWrites) || coversAccess(access, use.access));
  };
  const auto ordered = [&](const Use& use) { return covers(use.orderedAfter, stage) || named(use); };
  if (sub.written) {
    if (!ordered(sub.write)) return "not ordered after the last write";
    bool seen = named(sub.write);
    for (const auto& [stages, accesses] : sub.visible)
      seen = seen || (covers(stages, stage) && coversAccess(accesses, access));
    if (!seen) return "the last write is not visible to it";
  }
  if (writes) {
    for (const Use& read : sub.reads)
      if (!ordered(read)) return "a write not ordered after an earlier read";
  }
  return {};
}

void applyBarrier(Sub& sub, const Barrier& b, bool image) {
  const auto order = [&](Use& use) {
    if (reaches(b.srcStage, use.stage | use.orderedAfter)) use.orderedAfter |= expandStages(b.dstStage);
  };
  if (sub.written) {
    if (reaches(b.srcStage, sub.write.stage | sub.write.orderedAfter) && !sub.available)
      sub.available = covers(b.srcStage, sub.write.stage) && coversAccess(b.srcAccess, sub.write.access);
    const bool after = reaches(b.srcStage, sub.write.stage | sub.write.orderedAfter);
    order(sub.write);
    if (sub.available && after) sub.visible.push_back({b.dstStage, b.dstAccess});
  }
  for (Use& read : sub.reads) order(read);
  if (image && b.oldLayout != b.newLayout) {
    // The transition: a write ordered after what the first scope reached, visible to the second.
    sub.layout = b.newLayout;
    sub.written = true;
    sub.write = {b.srcStage, 0, expandStages(b.dstStage)};
    sub.available = true;
    sub.visible = {{b.dstStage, b.dstAccess}};
    sub.reads.clear();
  }
}

void applyAccess(Sub& sub, Stages stage, Accesses access, bool writes) {
  if (writes) {
    sub.written = true;
    sub.write = {stage, access & kWrites, 0};  // what must be made available: the writing half
    sub.available = false;
    sub.visible.clear();
    sub.reads.clear();
  } else {
    sub.reads.push_back({stage, access, 0});
  }
}

constexpr uint32_t kMips = 4, kLayers = 3;

class Oracle {
 public:
  Oracle(const FrameGraph& graph, std::vector<bool> isImage, std::vector<ResourceState> entries)
      : graph_(graph), isImage_(std::move(isImage)), exits_(entries) {
    for (uint32_t r = 0; r < isImage_.size(); ++r) {
      for (uint32_t s = 0; s < (isImage_[r] ? kMips * kLayers : 1); ++s) {
        Sub& sub = subs_[{r, s}];
        sub.layout = entries[r].layout;
        // The entry state is the host's last use. A write: pending, seen by nothing yet. A
        // read: pending too (a later write waits for it), and the host's earlier writes
        // are visible to it.
        sub.written = true;
        const Accesses written = expandAccesses(entries[r].access) & kWrites;
        if (written != 0) {
          sub.write = {entries[r].stage, entries[r].access, 0};
        } else {
          sub.write = {0, 0, entries[r].stage};
          sub.available = true;
          sub.visible = {{entries[r].stage, entries[r].access}};
          sub.reads = {{entries[r].stage, entries[r].access, 0}};
        }
      }
    }
  }

  // Replays `passes` (declaration index -> accesses) through the compiled plan; returns
  // every problem found, one a line.
  std::string check(const std::map<uint32_t, std::vector<AccessRecord>>& passes) {
    const CompiledGraph& plan = graph_.compiled();
    for (const PassPlan& pass : plan.passes) {
      const auto found = passes.find(pass.pass);
      const std::vector<AccessRecord> none;
      const std::vector<AccessRecord>& accesses = found == passes.end() ? none : found->second;
      step(pass, "pass " + std::string(graph_.passName(pass.pass)), false, [&](auto&& visit) {
        for (const AccessRecord& a : accesses) {
          const AccessInfo& info = accessInfo(a.access);
          visit(a.resource, a.range, info.stage, info.access, info.layout, info.writes);
        }
      });
    }
    // The exit: every resource the graph used goes back to its entry state (no exit state
    // given), as if the host's next use came at it: ordered after every use, the last
    // write visible to it.
    std::vector<bool> used(isImage_.size(), false);
    for (const auto& [pass, accesses] : passes)
      for (const AccessRecord& a : accesses) used[a.resource] = true;
    step(plan.exit, "the exit", true, [&](auto&& visit) {
      for (uint32_t r = 0; r < isImage_.size(); ++r) {
        if (!used[r]) continue;
        const ResourceState& state = exits_[r];
        visit(r, Subresource{0, isImage_[r] ? kMips : 1, 0, isImage_[r] ? kLayers : 1}, state.stage,
              state.access, state.layout, true);
      }
    });
    return problems_.str();
  }

 private:
  // Applies `pass`'s barriers, then the accesses `forEachAccess` visits, checking both.
  template <typename ForEach>
  void step(const PassPlan& pass, const std::string& where, bool exit, ForEach forEachAccess) {
    const CompiledGraph& plan = graph_.compiled();
    struct Applied {
      Barrier barrier;
      uint32_t resource;
      std::vector<uint32_t> subs;
      bool justified = false;
    };
    std::vector<Applied> applied;
    for (uint32_t i = 0; i < pass.imageBarriers.count; ++i) {
      const ImageBarrierPlan& b = plan.imageBarriers[pass.imageBarriers.first + i];
      Applied a{{b.srcStage, b.dstStage, b.srcAccess, b.dstAccess, b.oldLayout, b.newLayout}, b.resource, {}};
      for (uint32_t m = b.baseMip; m < b.baseMip + b.mipCount; ++m)
        for (uint32_t l = b.baseLayer; l < b.baseLayer + b.layerCount; ++l) a.subs.push_back(m * kLayers + l);
      applied.push_back(a);
    }
    for (uint32_t i = 0; i < pass.bufferBarriers.count; ++i) {
      const BufferBarrierPlan& b = plan.bufferBarriers[pass.bufferBarriers.first + i];
      applied.push_back({{b.srcStage, b.dstStage, b.srcAccess, b.dstAccess, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_UNDEFINED},
                         b.resource,
                         {0}});
    }
    // What each access would find without this pass's barriers: a barrier is justified on
    // a subresource when the access there needed it.
    std::map<std::pair<uint32_t, uint32_t>, Sub> before = subs_;
    for (Applied& a : applied) {
      for (const uint32_t s : a.subs) {
        Sub& sub = subs_[{a.resource, s}];
        if (isImage_[a.resource] && a.barrier.oldLayout != VK_IMAGE_LAYOUT_UNDEFINED &&
            a.barrier.oldLayout != sub.layout)
          problems_ << where << ": resource " << a.resource << " sub " << s << ": a barrier from layout "
                    << a.barrier.oldLayout << " but it is in " << sub.layout << "\n";
        applyBarrier(sub, a.barrier, isImage_[a.resource]);
      }
    }
    forEachAccess([&](uint32_t r, const Subresource& range, Stages stage, Accesses access,
                      VkImageLayout layout, bool writes) {
      for (uint32_t m = range.baseMip; m < range.baseMip + range.mipCount; ++m) {
        for (uint32_t l = range.baseLayer; l < range.baseLayer + range.layerCount; ++l) {
          const uint32_t s = isImage_[r] ? m * kLayers + l : 0;
          Sub& sub = subs_[{r, s}];
          if (const std::string why = hazard(sub, stage, access, layout, writes, isImage_[r], exit);
              !why.empty())
            problems_ << where << ": resource " << r << " mip " << m << " layer " << l << ": " << why << "\n";
          const bool needed =
              !hazard(before[{r, s}], stage, access, layout, writes, isImage_[r], exit).empty();
          for (Applied& a : applied)
            if (a.resource == r && std::find(a.subs.begin(), a.subs.end(), s) != a.subs.end() && needed)
              a.justified = true;
          applyAccess(sub, stage, access, writes);
        }
      }
    });
    for (const Applied& a : applied) {
      if (!a.justified)
        problems_ << where << ": a barrier on resource " << a.resource << " covers no hazard\n";
    }
  }

  const FrameGraph& graph_;
  std::vector<bool> isImage_;
  std::vector<ResourceState> exits_;
  std::map<std::pair<uint32_t, uint32_t>, Sub> subs_;
  std::ostringstream problems_;
};

struct Handles {
  std::vector<Texture> textures;
  std::vector<Buffer> buffers;
};
constexpr auto kNoExecute = [](const Handles&, PassContext&) {};

const Access kImageAccesses[] = {
    Access::SampledCompute,      Access::SampledFragment,         Access::StorageReadCompute,
    Access::StorageWriteCompute, Access::StorageReadWriteCompute, Access::TransferSrc,
    Access::TransferDst};
const Access kBufferAccesses[] = {Access::StorageBufferReadCompute,
                                  Access::StorageBufferWriteCompute,
                                  Access::StorageBufferReadWriteCompute,
                                  Access::UniformCompute,
                                  Access::TransferSrc,
                                  Access::TransferDst};

// A graph of imported resources (no aliasing, no culling: every pass has a side effect)
// and the accesses it declared, checked by the oracle.
class OracleGraph {
 public:
  OracleGraph(uint32_t images, uint32_t buffers) {
    const ResourceState imageEntry{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    const ResourceState bufferEntry{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    for (uint32_t i = 0; i < images; ++i) {
      ImportedTexture host;
      host.image = reinterpret_cast<VkImage>(uintptr_t(0x1000 + i));
      host.desc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 64, 64, kMips);
      host.desc.layers = kLayers;
      host.desc.type = TextureType::Array2D;
      host.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                   VK_IMAGE_USAGE_TRANSFER_DST_BIT;
      host.entry = imageEntry;
      textures.push_back(graph.importTexture("image" + std::to_string(i), host));
      isImage.push_back(true);
      entries.push_back(imageEntry);
    }
    for (uint32_t i = 0; i < buffers; ++i) {
      ImportedBuffer host;
      host.buffer = reinterpret_cast<VkBuffer>(uintptr_t(0x2000 + i));
      host.desc = {4096};
      host.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
      host.entry = bufferEntry;
      bufferHandles.push_back(graph.importBuffer("buffer" + std::to_string(i), host));
      isImage.push_back(false);
      entries.push_back(bufferEntry);
    }
  }

  // A pass with image accesses (image index, range, access) and buffer ones (index, access).
  void pass(const std::vector<std::tuple<uint32_t, Subresource, Access>>& imageUses,
            const std::vector<std::pair<uint32_t, Access>>& bufferUses) {
    const uint32_t index = passCount++;
    std::vector<AccessRecord>& records = declared[index];
    graph.addPass<Handles>(
        "p" + std::to_string(index),
        [&](Builder& b, Handles&) {
          for (const auto& [image, range, access] : imageUses) {
            records.push_back({graph.resourceOf(textures[image]), range, access});
            textures[image] = accessInfo(access).writes ? b.write(textures[image], access, range)
                                                        : b.read(textures[image], access, range);
          }
          for (const auto& [buffer, access] : bufferUses) {
            records.push_back({graph.resourceOf(bufferHandles[buffer]), {0, 1, 0, 1}, access});
            bufferHandles[buffer] = accessInfo(access).writes ? b.write(bufferHandles[buffer], access)
                                                              : b.read(bufferHandles[buffer], access);
          }
          b.sideEffect();
        },
        kNoExecute);
  }

  std::string compileAndCheck() {
    if (const Status status = graph.compile(device); !status) return "compile: " + status.error().message;
    Oracle oracle(graph, isImage, entries);
    const std::string problems = oracle.check(declared);
    return problems.empty() ? problems : problems + describe();
  }

  // The graph and its plan, for a failure's message.
  std::string describe() const {
    std::ostringstream text;
    const CompiledGraph& plan = graph.compiled();
    const auto barriers = [&](const PassPlan& pass) {
      for (uint32_t i = 0; i < pass.imageBarriers.count; ++i) {
        const ImageBarrierPlan& b = plan.imageBarriers[pass.imageBarriers.first + i];
        text << "    image barrier r" << b.resource << " mips " << b.baseMip << "+" << b.mipCount
             << " layers " << b.baseLayer << "+" << b.layerCount << " " << std::hex << b.srcStage << "/"
             << b.srcAccess << " -> " << b.dstStage << "/" << b.dstAccess << std::dec << " layout "
             << b.oldLayout << " -> " << b.newLayout << "\n";
      }
      for (uint32_t i = 0; i < pass.bufferBarriers.count; ++i) {
        const BufferBarrierPlan& b = plan.bufferBarriers[pass.bufferBarriers.first + i];
        text << "    buffer barrier r" << b.resource << " " << std::hex << b.srcStage << "/" << b.srcAccess
             << " -> " << b.dstStage << "/" << b.dstAccess << std::dec << "\n";
      }
    };
    for (const PassPlan& pass : plan.passes) {
      text << "  " << graph.passName(pass.pass) << ":\n";
      barriers(pass);
      if (const auto it = declared.find(pass.pass); it != declared.end()) {
        for (const AccessRecord& a : it->second)
          text << "    uses r" << a.resource << " mips " << a.range.baseMip << "+" << a.range.mipCount
               << " layers " << a.range.baseLayer << "+" << a.range.layerCount << " "
               << accessInfo(a.access).name << "\n";
      }
    }
    text << "  exit:\n";
    barriers(plan.exit);
    return text.str();
  }

  FrameGraph graph;
  test::MockGraphDevice device;
  std::vector<Texture> textures;
  std::vector<Buffer> bufferHandles;
  std::vector<bool> isImage;
  std::vector<ResourceState> entries;
  std::map<uint32_t, std::vector<AccessRecord>> declared;
  uint32_t passCount = 0;
};

// Issue 29's first planner mutation: write -> read -> write again in one layout, then read
// again: the second read needs its own barrier after the second write.
TEST(GraphBarrierOracle, ASecondReadAfterWriteReadWriteInOneLayoutIsCovered) {
  OracleGraph g(1, 1);
  const Subresource all{0, kMips, 0, kLayers};
  for (const Access access : {Access::StorageWriteCompute, Access::StorageReadCompute,
                              Access::StorageWriteCompute, Access::StorageReadCompute})
    g.pass({{0, all, access}}, {});
  for (const Access access : {Access::StorageBufferWriteCompute, Access::StorageBufferReadCompute,
                              Access::StorageBufferWriteCompute, Access::StorageBufferReadCompute})
    g.pass({}, {{0, access}});
  const std::string problems = g.compileAndCheck();
  EXPECT_EQ(problems, "");
}

// The second: two non-adjacent mips with identical transitions in one pass (mip 0 and mip
// 2, mip 1 left alone): each keeps its own barrier and transition.
TEST(GraphBarrierOracle, NonAdjacentMipsWithIdenticalTransitionsEachGetTheirBarrier) {
  OracleGraph g(1, 0);
  g.pass({{0, {0, kMips, 0, kLayers}, Access::StorageWriteCompute}}, {});
  g.pass({{0, {0, 1, 0, kLayers}, Access::SampledCompute}, {0, {2, 1, 0, kLayers}, Access::SampledCompute}},
         {});
  g.pass({{0, {1, 1, 0, kLayers}, Access::StorageReadCompute}}, {});
  EXPECT_EQ(g.compileAndCheck(), "");
}

// The oracle itself can fail: a plan with a barrier taken out is caught.
TEST(GraphBarrierOracle, TheOracleCatchesAMissingBarrier) {
  OracleGraph g(0, 1);
  g.pass({}, {{0, Access::StorageBufferWriteCompute}});
  g.pass({}, {{0, Access::StorageBufferReadCompute}});
  ASSERT_EQ(g.graph.compile(g.device).ok(), true);
  CompiledGraph& plan = const_cast<CompiledGraph&>(g.graph.compiled());
  for (PassPlan& pass : plan.passes) pass.bufferBarriers = {};
  Oracle oracle(g.graph, g.isImage, g.entries);
  EXPECT_NE(oracle.check(g.declared).find("not ordered after the last write"), std::string::npos);
}

TEST(GraphBarrierOracle, RandomGraphsAreCoveredExactly) {
  std::mt19937 random(29);
  const auto pick = [&](uint32_t n) { return uint32_t(random() % n); };
  for (int trial = 0; trial < 3000; ++trial) {
    const uint32_t images = 1 + pick(3), buffers = pick(3);
    OracleGraph g(images, buffers);
    const uint32_t passes = 2 + pick(10);
    for (uint32_t p = 0; p < passes; ++p) {
      std::vector<std::tuple<uint32_t, Subresource, Access>> imageUses;
      std::vector<std::pair<uint32_t, Access>> bufferUses;
      // Up to two disjoint ranges of one image (split by mip), and maybe one buffer.
      const uint32_t image = pick(images);
      const uint32_t split = 1 + pick(kMips - 1);
      const uint32_t baseLayer = pick(kLayers), layers = 1 + pick(kLayers - baseLayer);
      imageUses.push_back(
          {image, {pick(split), 1, baseLayer, layers}, kImageAccesses[pick(std::size(kImageAccesses))]});
      auto& first = std::get<1>(imageUses.back());
      first.mipCount = 1 + pick(split - first.baseMip);
      if (pick(2)) {
        const uint32_t base = split + pick(kMips - split);
        imageUses.push_back({image,
                             {base, 1 + pick(kMips - base), 0, kLayers},
                             kImageAccesses[pick(std::size(kImageAccesses))]});
      }
      if (buffers > 0 && pick(2))
        bufferUses.push_back({pick(buffers), kBufferAccesses[pick(std::size(kBufferAccesses))]});
      g.pass(imageUses, bufferUses);
    }
    const std::string problems = g.compileAndCheck();
    ASSERT_EQ(problems, "") << "trial " << trial;
  }
}

}  // namespace
}  // namespace prism::graph
