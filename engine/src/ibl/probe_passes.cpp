#include "ibl/probe_passes.hpp"

#include <optional>
#include <thread>

#include "try.hpp"

namespace prism::ibl {

Result<ProbePasses> ProbePasses::create(vk::ContextState& state) {
  // Pipeline creation is thread-safe in Vulkan; these passes allocate no memory.
  std::optional<Result<passes::IrradianceCube>> irradiance;
  std::optional<Result<passes::IrradianceSh>> sh;
  std::optional<Result<passes::BrdfLut>> lut;
  std::optional<Result<passes::EnvironmentTiles>> tiles;
  std::thread second([&] {
    irradiance = passes::IrradianceCube::create(state);
    tiles = passes::EnvironmentTiles::create(state);
    sh = passes::IrradianceSh::create(state);
    lut = passes::BrdfLut::create(state);
  });
  auto mips = passes::MipChain::create(state);
  auto specular = passes::SpecularPrefilter::create(state);
  second.join();
  ProbePasses passes;
  PRISM_TRY_ASSIGN(passes.mips_, std::move(mips));
  PRISM_TRY_ASSIGN(passes.specular_, std::move(specular));
  PRISM_TRY_ASSIGN(passes.irradiance_, std::move(*irradiance));
  PRISM_TRY_ASSIGN(passes.sh_, std::move(*sh));
  PRISM_TRY_ASSIGN(passes.lut_, std::move(*lut));
  PRISM_TRY_ASSIGN(passes.tiles_, std::move(*tiles));
  return passes;
}

ProbeResults ProbePasses::add(graph::FrameGraph& graph, graph::Texture environment,
                              const ProbeSettings& settings, ProbeTargets targets) const {
  using graph::TextureDesc;
  const TextureDesc environmentDesc = graph.textureDesc(environment);
  if (!targets.specular.valid()) {
    targets.specular = graph.create(
        "probe.specular",
        TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, environmentDesc.width, environmentDesc.mipLevels));
  }
  if (!targets.irradiance.valid()) {
    targets.irradiance = graph.create(
        "probe.irradiance", TextureDesc::cube(VK_FORMAT_R16G16B16A16_SFLOAT, settings.irradianceSize));
  }
  if (!targets.sh.valid())
    targets.sh = graph.create("probe.sh9", graph::BufferDesc{passes::IrradianceSh::kCoefficientBytes});
  if (!targets.brdfLut.valid()) {
    targets.brdfLut = graph.create(
        "probe.brdf_lut", TextureDesc::image2D(passes::BrdfLut::kFormat, settings.lutSize, settings.lutSize));
  }
  if (!targets.averageAlbedo.valid()) {
    targets.averageAlbedo =
        graph.create("probe.brdf_lut.average_albedo",
                     TextureDesc::image2D(passes::BrdfLut::kAverageFormat, settings.lutSize, 1));
  }

  ProbeResults results;
  results.environment = mips_.add(graph, environment);
  // One tile tree for the irradiance cube and the rough specular levels.
  const passes::EnvironmentTiles::Tiles tiles = tiles_.add(graph, results.environment, "environment");
  results.lighting.specular =
      specular_.add(graph, results.environment, tiles, targets.specular, settings.specular);
  results.lighting.irradiance = irradiance_.add(graph, results.environment, tiles, targets.irradiance);
  results.lighting.sh = sh_.add(graph, results.environment, targets.sh);
  const passes::BrdfLut::Textures lut = lut_.add(graph, targets.brdfLut, targets.averageAlbedo);
  results.lighting.brdfLut = lut.lut;
  results.averageAlbedo = lut.averageAlbedo;
  return results;
}

}  // namespace prism::ibl
