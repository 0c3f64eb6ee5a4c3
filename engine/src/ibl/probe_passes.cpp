#include "prism/ibl/probe_passes.hpp"

#include <optional>
#include <string>
#include <utility>

#include "passes/brdf_lut.hpp"
#include "passes/environment_tiles.hpp"
#include "passes/irradiance_cube.hpp"
#include "passes/irradiance_sh.hpp"
#include "passes/radiance_store.hpp"
#include "passes/specular_prefilter.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"
#include "vk/formats.hpp"
#include "vk/in_parallel.hpp"

namespace prism::ibl {

static_assert(ProbeSettings::kDefaultIrradianceSize == passes::IrradianceCube::kDefaultSize);
static_assert(ProbeSettings::kDefaultLutSize == passes::BrdfLut::kDefaultSize);
static_assert(ProbeTargets::kLutFormat == ProbeTargets::kLutFormat);
static_assert(ProbeTargets::kAverageAlbedoFormat == ProbeTargets::kAverageAlbedoFormat);
static_assert(ProbeTargets::kShBytes == ProbeTargets::kShBytes);
static_assert(ProbeTargets::kClampedBytes == passes::kRadianceStoreBytes);

struct ProbePasses::Impl {
  passes::MipChain mips;
  passes::EnvironmentTiles tiles;
  passes::SpecularPrefilter specular;
  passes::IrradianceCube irradiance;
  passes::IrradianceSh sh;
  passes::BrdfLut lut;
  vk::ContextState* state = nullptr;
};

Result<ProbePasses> ProbePasses::create(Context& context) {
  vk::ContextState& state = vk::stateOf(context);
  // Pipeline creation is thread-safe in Vulkan; these passes allocate no memory.
  std::optional<Result<passes::IrradianceCube>> irradiance;
  std::optional<Result<passes::IrradianceSh>> sh;
  std::optional<Result<passes::BrdfLut>> lut;
  std::optional<Result<passes::EnvironmentTiles>> tiles;
  std::optional<Result<passes::MipChain>> mips;
  std::optional<Result<passes::SpecularPrefilter>> specular;
  vk::inParallel(
      [&] {
        irradiance = passes::IrradianceCube::create(state);
        tiles = passes::EnvironmentTiles::create(state);
        sh = passes::IrradianceSh::create(state);
        lut = passes::BrdfLut::create(state);
      },
      [&] {
        mips = passes::MipChain::create(context);
        specular = passes::SpecularPrefilter::create(state);
      });
  auto impl = std::make_shared<Impl>();
  impl->state = &state;
  PRISM_TRY_ASSIGN(impl->mips, std::move(*mips));
  PRISM_TRY_ASSIGN(impl->specular, std::move(*specular));
  PRISM_TRY_ASSIGN(impl->irradiance, std::move(*irradiance));
  PRISM_TRY_ASSIGN(impl->sh, std::move(*sh));
  PRISM_TRY_ASSIGN(impl->lut, std::move(*lut));
  PRISM_TRY_ASSIGN(impl->tiles, std::move(*tiles));
  ProbePasses passes;
  passes.impl_ = std::move(impl);
  return passes;
}

ProbeResults ProbePasses::add(graph::FrameGraph& graph, graph::Texture environment,
                              const ProbeSettings& settings, ProbeTargets targets) const {
  using graph::TextureDesc;
  const TextureDesc environmentDesc = graph.textureDesc(environment);
  if (!targets.specular.valid()) {
    targets.specular = graph.create(
        "probe.specular",
        TextureDesc::cube(settings.storage.format, environmentDesc.width, environmentDesc.mipLevels));
  }
  if (!targets.irradiance.valid()) {
    targets.irradiance =
        graph.create("probe.irradiance", TextureDesc::cube(settings.storage.format, settings.irradianceSize));
  }
  if (!targets.sh.valid()) targets.sh = graph.create("probe.sh9", graph::BufferDesc{ProbeTargets::kShBytes});
  if (!targets.brdfLut.valid()) {
    targets.brdfLut = graph.create(
        "probe.brdf_lut", TextureDesc::image2D(ProbeTargets::kLutFormat, settings.lutSize, settings.lutSize));
  }
  if (!targets.averageAlbedo.valid()) {
    targets.averageAlbedo =
        graph.create("probe.brdf_lut.average_albedo",
                     TextureDesc::image2D(ProbeTargets::kAverageAlbedoFormat, settings.lutSize, 1));
  }

  // A target of another format than the storage's would be written past its range.
  std::string problem;
  for (const auto& [cube, name] :
       {std::pair{targets.specular, "specular"}, {targets.irradiance, "irradiance"}}) {
    if (const VkFormat format = graph.textureDesc(cube).format; format != settings.storage.format) {
      problem = std::string("the ") + name + " target is " + vk::formatName(format) +
                ", ProbeSettings::storage is " + vk::formatName(settings.storage.format);
    }
  }
  passes::RadianceStore store =
      passes::addRadianceStore(*impl_->state, graph, "probe", settings.storage, targets.clamped, problem);

  ProbeResults results;
  const passes::SpecularSettings& specular = settings.specular;
  const bool mipsRead = (specular.filtered && specular.lobeOpening == 0.0f) ||
                        environmentDesc.width > passes::EnvironmentTiles::kMaxLeafSize;
  results.environment =
      settings.environmentMips || mipsRead ? impl_->mips.add(graph, environment) : environment;
  // One tile tree for the irradiance cube and the rough specular levels.
  const passes::EnvironmentTiles::Tiles tiles = impl_->tiles.add(graph, results.environment, "environment");
  results.lighting.specular =
      impl_->specular.add(graph, results.environment, tiles, targets.specular, store, settings.specular);
  results.lighting.irradiance =
      impl_->irradiance.add(graph, results.environment, tiles, targets.irradiance, store);
  results.lighting.scale = settings.storage.scale;
  results.clamped = store.buffer;
  results.lighting.sh = impl_->sh.add(graph, results.environment, targets.sh);
  const passes::BrdfLut::Textures lut = impl_->lut.add(graph, targets.brdfLut, targets.averageAlbedo);
  results.lighting.brdfLut = lut.lut;
  results.averageAlbedo = lut.averageAlbedo;
  return results;
}

}  // namespace prism::ibl
