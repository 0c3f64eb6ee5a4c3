#include "prism/ibl/probe_set.hpp"

#include <glm/common.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <tuple>

#include "passes/environment_tiles.hpp"
#include "passes/irradiance_cube.hpp"
#include "passes/radiance_store.hpp"
#include "passes/specular_prefilter.hpp"
#include "prism/image/ktx2.hpp"
#include "prism/passes/cubemap_capture.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::ibl {
namespace {

constexpr const char* kItemNames[kProbeWorkKinds] = {"face", "mips", "level", "irradiance"};

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool isBox(const glm::vec3& lo, const glm::vec3& hi) {
  return finite(lo) && finite(hi) && lo.x < hi.x && lo.y < hi.y && lo.z < hi.z;
}

// Why `probe` cannot join a set; empty when it can.
std::string probeProblem(const ProbeDesc& probe) {
  const math::ProbeInfluence& influence = probe.influence;
  if (!finite(probe.position)) return "its position is not finite";
  if (!isBox(influence.boxMin, influence.boxMax)) return "its influence box is not a finite box with min < max";
  if (!(influence.blendDistance >= 0.0f) || !std::isfinite(influence.blendDistance))
    return "its blend distance must be finite and >= 0";
  if (!std::isfinite(influence.priority)) return "its priority is not finite";
  if (probe.boxProjection && !isBox(probe.projectionMin, probe.projectionMax))
    return "its projection box is not a finite box with min < max";
  if (!(probe.schedule.priority > 0.0f) || !std::isfinite(probe.schedule.priority))
    return "its schedule priority must be finite and above 0";
  return {};
}

std::string descProblem(const ProbeSetDesc& desc) {
  if (desc.name.empty()) return "no name";
  if (desc.capacity == 0 || desc.capacity > passes::LocalProbes::kMaxProbes)
    return "capacity " + std::to_string(desc.capacity) + ": expected 1 to " +
           std::to_string(passes::LocalProbes::kMaxProbes);
  if (!std::has_single_bit(desc.size) || desc.size < 4 || desc.size > 512)
    return "size " + std::to_string(desc.size) + ": expected a power of two from 4 to 512";
  if (desc.irradianceSize == 0 || desc.irradianceSize > 256)
    return "irradiance size " + std::to_string(desc.irradianceSize) + ": expected 1 to 256";
  if (!(desc.near > 0.0f) || !(desc.far > desc.near) || !std::isfinite(desc.far))
    return "near and far must be finite with 0 < near < far";
  if (const std::string problem = desc.filter.problem(); !problem.empty()) return "filter: " + problem;
  if (const std::string problem = desc.storage.problem(); !problem.empty()) return "storage: " + problem;
  return {};
}

// Whether `cube` and each of its faces are `size` x `size` texels.
bool cubeOfSize(const CubeRgba32f& cube, uint32_t size) {
  return cube.size == size && std::all_of(std::begin(cube.faces), std::end(cube.faces), [&](const ImageRgba32f& f) {
           return f.width == size && f.height == size && f.pixels.size() == size_t(size) * size * 4;
         });
}

// The brightest radiance channel of `cube`.
float brightest(const CubeRgba32f& cube) {
  float peak = 0.0f;
  for (const ImageRgba32f& face : cube.faces) {
    for (size_t i = 0; i < face.pixels.size(); ++i)
      if (i % 4 != 3) peak = std::max(peak, face.pixels[i]);
  }
  return peak;
}

// Why `baked` does not fit a set of `desc` with `levels` levels; empty when it does.
std::string bakedProblem(const BakedProbe& baked, const ProbeSetDesc& desc, uint32_t levels) {
  if (baked.specular.size() != levels || baked.specular[0].size != desc.size) {
    return "its specular chain is " +
           (baked.specular.empty() ? std::string("empty") : std::to_string(baked.specular[0].size)) +
           " wide with " + std::to_string(baked.specular.size()) + " levels; the set's is " +
           std::to_string(desc.size) + " with " + std::to_string(levels) + " (bake it at --size " +
           std::to_string(desc.size) + ")";
  }
  for (uint32_t level = 0; level < levels; ++level) {
    const uint32_t size = std::max(1u, desc.size >> level);
    if (!cubeOfSize(baked.specular[level], size))
      return "its specular level " + std::to_string(level) + " is not " + std::to_string(size) + " wide";
  }
  if (!cubeOfSize(baked.irradiance, desc.irradianceSize)) {
    return "its irradiance cube is " + std::to_string(baked.irradiance.size) + " wide; the set's is " +
           std::to_string(desc.irradianceSize) + " (bake it at --irradiance-size " +
           std::to_string(desc.irradianceSize) + ")";
  }
  float peak = brightest(baked.irradiance);
  for (const CubeRgba32f& level : baked.specular) peak = std::max(peak, brightest(level));
  if (!(peak * desc.storage.scale <= desc.storage.largest())) {
    return "it reaches " + std::to_string(peak) + ", past the set's storage (" +
           std::to_string(desc.storage.largest()) + " at scale " + std::to_string(desc.storage.scale) +
           "): lower ProbeSetDesc::storage.scale or store the set as float32";
  }
  return {};
}

// The six faces of each cube, one after another as `storage` holds them: what one copy
// region per level reads. (bakedProblem has checked that they fit.)
void appendFaces(const CubeRgba32f& cube, const CubeStorage& storage, std::vector<uint8_t>& bytes) {
  for (const ImageRgba32f& face : cube.faces) {
    for (size_t i = 0; i < face.pixels.size(); ++i) {
      const float value = i % 4 == 3 ? face.pixels[i] : face.pixels[i] * storage.scale;
      if (storage.format == VK_FORMAT_R16G16B16A16_SFLOAT) {
        const uint16_t half = glm::packHalf1x16(value);
        bytes.insert(bytes.end(), reinterpret_cast<const uint8_t*>(&half),
                     reinterpret_cast<const uint8_t*>(&half + 1));
      } else {
        bytes.insert(bytes.end(), reinterpret_cast<const uint8_t*>(&value),
                     reinterpret_cast<const uint8_t*>(&value + 1));
      }
    }
  }
}

}  // namespace

Result<BakedProbe> loadBakedProbe(const std::filesystem::path& folder) {
  // Read through one resolution of prism-bake's current set, so both files come from the
  // same bake even while another is being committed.
  std::error_code error;
  const std::filesystem::path set = std::filesystem::canonical(folder / ".prism-bake" / "current", error);
  if (!error) {
    auto baked = loadBakedProbe(set);
    if (!baked) return Error{baked.error().message + " (the current bake of " + folder.string() + ")"};
    return baked;
  }
  BakedProbe baked;
  PRISM_TRY_ASSIGN(baked.specular, loadKtx2Cube(folder / "specular.ktx2"));
  PRISM_TRY_ASSIGN(std::vector<CubeRgba32f> irradiance, loadKtx2Cube(folder / "irradiance.ktx2"));
  if (irradiance.size() != 1) {
    return Error{(folder / "irradiance.ktx2").string() + ": " + std::to_string(irradiance.size()) +
                 " levels; expected the irradiance cube alone"};
  }
  baked.irradiance = std::move(irradiance[0]);
  return baked;
}

passes::SpecularSettings runtimeSpecularFilter() {
  passes::SpecularSettings filter;
  // Doubling every level: the rough levels have few texels, and with few samples FIS
  // reads mips too coarse for small bright lights (on the photographs, 32 samples a level
  // past the third: 2-4x the error at level 5 and 6, for half the chain's cost).
  filter.samplesPerLevel = {32, 64, 128, 256, 512, 1024};
  filter.lobeOpening = 0.0f;   // filtered importance sampling for the smooth levels...
  filter.tileRoughness = 2.0f;  // ...and the rough ones: no tile tree a level
  return filter;
}

struct ProbeSet::Impl {
  ProbeSetDesc desc;
  uint32_t levels = 1;
  passes::CubemapCapture capture;
  passes::MipChain mips;
  passes::SpecularPrefilter specular;
  passes::EnvironmentTiles tiles;
  passes::IrradianceCube irradiance;
  std::optional<ProbeScheduler> scheduler;
  std::vector<ProbeDesc> probes;
  std::vector<std::vector<Draw>> snapshots;  // each probe's cycle's scene state
  std::vector<ProbeWorkItem> planned;
  std::vector<std::pair<uint32_t, BakedProbe>> uploads;  // static probes the next add() uploads
  vk::ContextState* state = nullptr;
  // Kept while the set lives: a frame still in flight may be reading them.
  std::vector<vk::Buffer> staging;

  // Records the copy of a static probe's cubes into its cube of the arrays.
  void upload(graph::FrameGraph& graph, uint32_t probe, const BakedProbe& baked, passes::LocalProbes& arrays);
  // Checks `probe` (and `baked`, for a static one) and takes it in; returns its index.
  Result<uint32_t> admit(const ProbeDesc& probe, const BakedProbe* baked);

  uint32_t baseLayer(const ProbeWorkItem& item) const { return 6 * (2 * item.probe + item.slot); }
  std::string passPrefix(const ProbeWorkItem& item) const {
    return desc.name + "." + kItemNames[uint32_t(item.kind)] + ".p" + std::to_string(item.probe) + "." +
           std::to_string(item.index) + "/";
  }
};

Result<ProbeSet> ProbeSet::create(Context& context, const ProbeSetDesc& desc) {
  if (const std::string problem = descProblem(desc); !problem.empty())
    return Error{"probe set \"" + desc.name + "\": " + problem};
  vk::ContextState& state = vk::stateOf(context);
  auto impl = std::make_shared<Impl>();
  impl->desc = desc;
  impl->state = &state;
  impl->levels = graph::TextureDesc::fullMipCount(desc.size);
  PRISM_TRY_ASSIGN(impl->capture, passes::CubemapCapture::create(context));
  PRISM_TRY_ASSIGN(impl->mips, passes::MipChain::create(context));
  PRISM_TRY_ASSIGN(impl->specular, passes::SpecularPrefilter::create(state));
  PRISM_TRY_ASSIGN(impl->tiles, passes::EnvironmentTiles::create(state));
  PRISM_TRY_ASSIGN(impl->irradiance, passes::IrradianceCube::create(state));
  impl->scheduler.emplace(ProbeCycleShape{6, impl->levels - 1, true});
  ProbeSet set;
  set.impl_ = std::move(impl);
  return set;
}

Result<uint32_t> ProbeSet::Impl::admit(const ProbeDesc& probe, const BakedProbe* baked) {
  const std::string where = "probe set \"" + desc.name + "\": " + (baked ? "static probe " : "probe ") +
                            std::to_string(probes.size());
  if (probes.size() == desc.capacity)
    return Error{where + ": the set is full (capacity " + std::to_string(desc.capacity) + ")"};
  std::string problem = probeProblem(probe);
  if (problem.empty() && baked) problem = bakedProblem(*baked, desc, levels);
  if (!problem.empty()) return Error{where + ": " + problem};
  probes.push_back(probe);
  snapshots.emplace_back();
  return baked ? scheduler->addStaticProbe() : scheduler->addProbe(probe.schedule);
}

Result<uint32_t> ProbeSet::addProbe(const ProbeDesc& probe) { return impl_->admit(probe, nullptr); }

Result<uint32_t> ProbeSet::addStaticProbe(const ProbeDesc& probe, BakedProbe baked) {
  ProbeDesc fixed = probe;
  fixed.schedule = {};  // never planned
  PRISM_TRY_ASSIGN(const uint32_t index, impl_->admit(fixed, &baked));
  impl_->uploads.emplace_back(index, std::move(baked));
  return index;
}

void ProbeSet::Impl::upload(graph::FrameGraph& graph, uint32_t probe, const BakedProbe& baked,
                            passes::LocalProbes& arrays) {
  std::vector<uint8_t> bytes;
  std::vector<VkBufferImageCopy> specularRegions;
  const uint32_t baseLayer = 6 * 2 * probe;  // slot 0: the static probe's one version
  for (uint32_t level = 0; level < baked.specular.size(); ++level) {
    VkBufferImageCopy region{};
    region.bufferOffset = bytes.size();
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, baseLayer, 6};
    region.imageExtent = {baked.specular[level].size, baked.specular[level].size, 1};
    specularRegions.push_back(region);
    appendFaces(baked.specular[level], desc.storage, bytes);
  }
  VkBufferImageCopy irradianceRegion{};
  irradianceRegion.bufferOffset = bytes.size();
  irradianceRegion.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, baseLayer, 6};
  irradianceRegion.imageExtent = {baked.irradiance.size, baked.irradiance.size, 1};
  appendFaces(baked.irradiance, desc.storage, bytes);

  const std::string name = desc.name + ".static" + std::to_string(probe);
  auto buffer = vk::createBuffer(
      *state, {bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUsage::Upload}, name + ".staging");
  struct Upload {
    graph::Texture specular, irradiance;
  };
  const VkBuffer source = buffer ? buffer->get() : VK_NULL_HANDLE;
  const Upload& uploaded = graph.addPass<Upload>(
      name + ".upload",
      [&](graph::Builder& b, Upload& d) {
        if (!buffer) b.fail(buffer.error().message);
        d.specular =
            b.write(arrays.specular, graph::Access::TransferDst, {0, graph::Subresource::kAll, baseLayer, 6});
        d.irradiance = b.write(arrays.irradiance, graph::Access::TransferDst, {0, 1, baseLayer, 6});
      },
      [this, source, specularRegions, irradianceRegion](const Upload& d, graph::PassContext& pass) {
        state->vk.vkCmdCopyBufferToImage(pass.commands(), source, pass.image(d.specular),
                                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(specularRegions.size()),
                                         specularRegions.data());
        state->vk.vkCmdCopyBufferToImage(pass.commands(), source, pass.image(d.irradiance),
                                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &irradianceRegion);
      });
  arrays.specular = uploaded.specular;
  arrays.irradiance = uploaded.irradiance;
  if (!buffer) return;
  std::memcpy(buffer->mapped(), bytes.data(), bytes.size());
  staging.push_back(std::move(*buffer));
}

uint32_t ProbeSet::probeCount() const { return uint32_t(impl_->probes.size()); }
const ProbeDesc& ProbeSet::probe(uint32_t probe) const { return impl_->probes[probe]; }
const ProbeSetDesc& ProbeSet::desc() const { return impl_->desc; }
void ProbeSet::markDirty(uint32_t probe) { impl_->scheduler->markDirty(probe); }
void ProbeSet::updateNow(uint32_t probe) { impl_->scheduler->updateNow(probe); }
uint64_t ProbeSet::generation(uint32_t probe) const { return impl_->scheduler->generation(probe); }
ProbeState ProbeSet::state(uint32_t probe) const { return impl_->scheduler->state(probe); }
ProbeScheduler& ProbeSet::scheduler() { return *impl_->scheduler; }
const ProbeScheduler& ProbeSet::scheduler() const { return *impl_->scheduler; }
const std::vector<ProbeWorkItem>& ProbeSet::planned() const { return impl_->planned; }

passes::LocalProbes ProbeSet::add(graph::FrameGraph& graph, uint64_t frame, const SceneView& scene,
                                  double budgetMs) {
  Impl& impl = *impl_;
  const ProbeSetDesc& desc = impl.desc;
  impl.planned = impl.scheduler->plan(frame, budgetMs);

  passes::LocalProbes local;
  const uint32_t cubes = 2 * desc.capacity;
  graph::TextureDesc specularDesc = graph::TextureDesc::cube(desc.storage.format, desc.size, impl.levels);
  specularDesc.layers = 6 * cubes;
  graph::TextureDesc irradianceDesc = graph::TextureDesc::cube(desc.storage.format, desc.irradianceSize);
  irradianceDesc.layers = 6 * cubes;
  local.specular = graph.persistent(desc.name + ".specular", specularDesc);
  local.irradiance = graph.persistent(desc.name + ".irradiance", irradianceDesc);
  local.scale = desc.storage.scale;

  for (const auto& [probe, baked] : impl.uploads) impl.upload(graph, probe, baked, local);
  impl.uploads.clear();

  // The arrays' writes this frame go through one store (its count the frame's).
  std::optional<passes::RadianceStore> store;
  const auto storeOf = [&]() -> passes::RadianceStore& {
    if (!store) store = passes::addRadianceStore(*impl.state, graph, desc.name, desc.storage);
    return *store;
  };
  std::map<uint32_t, graph::Texture> captures;  // the probes this frame works on
  const auto captureOf = [&](uint32_t probe) -> graph::Texture& {
    auto [it, added] = captures.try_emplace(probe);
    if (added) {
      it->second = graph.persistent(desc.name + ".capture" + std::to_string(probe),
                                    graph::TextureDesc::cube(graph::kRadianceFormat, desc.size, impl.levels));
    }
    return it->second;
  };
  for (const ProbeWorkItem& item : impl.planned) {
    const ProbeDesc& probe = impl.probes[item.probe];
    graph::Texture& capture = captureOf(item.probe);
    graph.setPassPrefix(impl.passPrefix(item));
    switch (item.kind) {
      case ProbeWork::CaptureFace: {
        std::vector<Draw>& snapshot = impl.snapshots[item.probe];
        if (item.startsCycle) snapshot.assign(scene.draws.begin(), scene.draws.end());
        SceneView view = scene;
        view.draws = snapshot;
        passes::CaptureSettings settings;
        settings.probe = probe.position;
        settings.near = desc.near;
        settings.far = desc.far;
        settings.skyColor = desc.skyColor;
        capture = impl.capture.addFace(graph, view, settings, capture, item.index);
        break;
      }
      case ProbeWork::MipChain:
        capture = impl.mips.add(graph, capture);
        local.specular = impl.specular.addLevel(graph, capture, nullptr, local.specular, storeOf(), 0,
                                                desc.filter, impl.baseLayer(item));
        break;
      case ProbeWork::PrefilterLevel: {
        std::optional<passes::EnvironmentTiles::Tiles> tiles;
        if (passes::SpecularPrefilter::readsTiles(item.index, impl.levels, desc.filter))
          tiles = impl.tiles.add(graph, capture, "capture");
        local.specular = impl.specular.addLevel(graph, capture, tiles ? &*tiles : nullptr, local.specular,
                                                storeOf(), item.index, desc.filter, impl.baseLayer(item));
        break;
      }
      case ProbeWork::Irradiance: {
        const passes::EnvironmentTiles::Tiles tiles = impl.tiles.add(graph, capture, "capture");
        local.irradiance =
            impl.irradiance.add(graph, capture, tiles, local.irradiance, storeOf(), impl.baseLayer(item));
        break;
      }
    }
  }
  graph.setPassPrefix("");
  if (store) local.clamped = store->buffer;

  // The probes with a complete version, each at its live cube.
  for (uint32_t i = 0; i < impl.probes.size(); ++i) {
    if (impl.scheduler->generation(i) == 0) continue;
    const ProbeDesc& probe = impl.probes[i];
    local.probes.push_back({probe.influence, probe.position, probe.boxProjection, probe.projectionMin,
                            probe.projectionMax, 2 * i + impl.scheduler->liveSlot(i)});
  }
  return local;
}

void ProbeSet::measured(std::span<const graph::PassTiming> timings) {
  const Impl& impl = *impl_;
  // "<name>.<item>.p<probe>.<index>/<pass>": sum each item's passes.
  std::map<std::tuple<uint32_t, uint32_t, uint32_t>, double> items;
  const std::string prefix = impl.desc.name + ".";
  for (const graph::PassTiming& timing : timings) {
    if (timing.pass.rfind(prefix, 0) != 0) continue;
    for (uint32_t kind = 0; kind < kProbeWorkKinds; ++kind) {
      const std::string head = prefix + kItemNames[kind] + ".p";
      if (timing.pass.rfind(head, 0) != 0) continue;
      unsigned probe = 0, index = 0;
      if (std::sscanf(timing.pass.c_str() + head.size(), "%u.%u/", &probe, &index) == 2)
        items[{kind, probe, index}] += timing.milliseconds;
    }
  }
  for (const auto& [key, milliseconds] : items) {
    const auto [kind, probe, index] = key;
    impl_->scheduler->measured({probe, ProbeWork(kind), index}, milliseconds);
  }
}

}  // namespace prism::ibl
