// A probe bake, as prism-bake runs it: a source cube (a scene capture or an environment
// image) and everything prefiltered from it, read back to the CPU.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "prism/context.hpp"
#include "prism/image.hpp"
#include "prism/image/radiance_policy.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/math/sh9.hpp"
#include "prism/passes/specular_settings.hpp"

namespace prism::bake {

enum class Source { DefaultScene, GltfScene, Equirect, SphereMap, Faces };

struct Settings {
  Source source = Source::DefaultScene;
  std::filesystem::path input;                 // environment image or glTF file
  std::array<std::filesystem::path, 6> faces;  // Source::Faces
  std::optional<glm::vec3> probe;              // scenes: default is the scene's own probe
  uint32_t size = 256;
  uint32_t irradianceSize = 32;
  // The smooth specular levels by filtered importance sampling with this many samples at
  // level 1 (faster, noisier); none: the adaptive tile quadrature (SpecularSettings).
  std::optional<uint32_t> samples;
  uint32_t lutSize = 128;
  NonFinitePixels nonFinite = NonFinitePixels::Error;  // NaN/Inf in an environment image
  std::optional<std::filesystem::path> assetRoot;       // glTF uris may lead here (default: its folder)
  // Equirect sources: take the sun out as a light (Results::sun) and prefilter the rest.
  std::optional<SunExtraction> extractSun;
};

struct Timing {
  std::string stage;
  double milliseconds;
};

struct Results {
  CubeRgba32f environment;
  std::vector<CubeRgba32f> specular;  // level 0 first
  CubeRgba32f irradiance;
  math::Sh9 sh;
  ImageRgba32f brdfLut;           // (A, B, E_avg of the row's roughness, 1)
  std::vector<Timing> timings;    // CPU wall time per stage
  std::vector<Timing> gpuPasses;  // GPU time per frame graph pass (timestamp queries)
  uint64_t peakDeviceBytes = 0;
  std::string repairs;  // what the hostile-pixel policy changed in the source, one line each
  std::optional<SunLight> sun;  // Settings::extractSun: the sun, taken out of `environment`
};

// Runs the whole bake on `context` (headless). `progress` gets one line per stage (null:
// none).
Result<Results> run(Context& context, const Settings& settings, void (*progress)(const std::string&));

}  // namespace prism::bake
