#include "specular_study.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <random>
#include <thread>

#include "graph/execute_one_shot.hpp"
#include "graph/texture_io.hpp"
#include "math/cube_map.hpp"
#include "math/ggx.hpp"
#include "passes/specular_prefilter.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/passes/mipgen.hpp"
#include "prism/try.hpp"
#include "test_cubes.hpp"

namespace prism::test {

using graph::TextureDesc;

namespace {

// A sky brightening towards +Y, plus `sunlight(cos(d, sun))` in a warm tint.
template <typename Sunlight>
CubeRgba32f skyWith(uint32_t size, Sunlight sunlight) {
  const glm::vec3 sun = glm::normalize(glm::vec3(-0.4f, 0.7f, 0.5f));
  return cubeFromDirections(
      size,
      [&](const glm::vec3& d) {
        const float up = std::max(0.0f, d.y);
        const float s = sunlight(glm::dot(d, sun));
        return glm::vec3(0.2f + 1.5f * up + s, 0.3f + up + 0.9f * s, 0.5f + 0.8f * up + 0.7f * s);
      },
      Precision::Half);
}

}  // namespace

CubeRgba32f skyWithSun(uint32_t size) {
  return skyWith(size, [](float toSun) {
    const float glow = std::pow(std::max(0.0f, toSun), 64.0f) * 50.0f;
    const float disc = toSun > std::cos(0.1f) ? 100.0f : 0.0f;
    return glow + disc;
  });
}

CubeRgba32f skyWithTinySun(uint32_t size) {
  return skyWith(size, [](float toSun) { return toSun > std::cos(0.05f) ? 2000.0f : 0.0f; });
}

CubeRgba32f highFrequencyChecker(uint32_t size) {
  return cubeFromDirections(
      size,
      [](const glm::vec3& d) {
        const float k = 12.0f;  // half a period per ~15 degrees
        const bool bright = std::sin(k * d.x) * std::sin(k * d.y) * std::sin(k * d.z) > 0.0f;
        return bright ? glm::vec3(4.0f, 3.5f, 3.0f) : glm::vec3(0.1f, 0.12f, 0.15f);
      },
      Precision::Half);
}

glm::dvec3 referencePrefilter(const CubeRgba32f& source, const glm::dvec3& n, float roughness) {
  const float alpha = std::max(roughness * roughness, 1e-4f);
  glm::dvec3 sum(0.0);
  double weight = 0.0;
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < source.size; ++y) {
      for (uint32_t x = 0; x < source.size; ++x) {
        const glm::dvec3 l(math::cubeTexelDirection(math::CubeFace(face), x, y, source.size));
        const double nol = glm::dot(n, l);
        if (nol <= 0.0) continue;
        const glm::dvec3 h = glm::normalize(n + l);
        const double w = math::ggxDistribution(float(glm::dot(n, h)), alpha) * nol *
                         math::cubeTexelSolidAngle(x, y, source.size);
        const float* texel = source.faces[face].at(x, y);
        sum += glm::dvec3(texel[0], texel[1], texel[2]) * w;
        weight += w;
      }
    }
  }
  return sum / weight;
}

Result<SpecularRun> runSpecularChain(Context& context, const CubeRgba32f& source, uint32_t levels,
                                     const passes::SpecularSettings& settings) {
  vk::ContextState& state = vk::stateOf(context);
  PRISM_TRY_ASSIGN(const passes::MipChain mips, passes::MipChain::create(context));
  PRISM_TRY_ASSIGN(const passes::SpecularPrefilter specular, passes::SpecularPrefilter::create(state));
  PRISM_TRY_ASSIGN(const passes::EnvironmentTiles tileTree, passes::EnvironmentTiles::create(state));
  const TextureDesc environmentDesc =
      TextureDesc::cube(graph::kRadianceFormat, source.size, TextureDesc::fullMipCount(source.size));
  const TextureDesc chainDesc = TextureDesc::cube(graph::kRadianceFormat, source.size, levels);
  PRISM_TRY_ASSIGN(vk::Image environment,
                   graph::createFloatTexture(state, environmentDesc, source.faces, "study.environment"));
  SpecularRun run;
  PRISM_TRY_ASSIGN(run.chain, graph::createFloatTexture(state, chainDesc, {}, "study.specular"));
  graph::GraphResources resources(context);
  resources.enableTimestamps(true);
  graph::FrameGraph graph;
  const graph::Texture env =
      mips.add(graph, graph.importTexture("environment", graph::importRested(environment, environmentDesc)));
  passes::RadianceStore store = passes::addRadianceStore(state, graph, "study", ibl::CubeStorage::float32());
  specular.add(graph, env, tileTree.add(graph, env, "study"),
               graph.importTexture("specular", graph::importRested(run.chain, chainDesc)), store, settings);
  PRISM_TRY(graph.compile(resources));
  PRISM_TRY(graph::executeOneShot(state, graph, resources, "study.specular"));
  PRISM_TRY_ASSIGN(const std::vector<graph::PassTiming> timings, resources.passTimings());
  run.levelGpuMs.assign(levels, 0.0);
  for (const graph::PassTiming& timing : timings) {
    for (uint32_t level = 0; level < levels; ++level) {
      if (timing.pass == "specular.level" + std::to_string(level)) {
        run.levelGpuMs[level] = timing.milliseconds;
        run.totalGpuMs += timing.milliseconds;
      }
    }
  }
  return run;
}

Result<std::vector<double>> levelErrors(vk::ContextState& state, const CubeRgba32f& source,
                                        const vk::Image& chain, uint32_t levels, int probes, Probes where) {
  std::vector<double> rms(levels, 0.0);
  std::mt19937 random(5);
  for (uint32_t level = 1; level < levels; ++level) {
    const uint32_t size = std::max(1u, source.size >> level);
    PRISM_TRY_ASSIGN(const CubeRgba32f cube, graph::readFloatCube(state, chain, level));
    const auto& faces = cube.faces;
    struct Probe {
      uint32_t face, x, y;
      double squared = 0.0;
    };
    std::vector<Probe> picked(probes);
    for (Probe& p : picked) {
      p = {uint32_t(random() % 6), uint32_t(random() % size), uint32_t(random() % size)};
      if (where == Probes::FaceEdges) {  // move it onto one of the four edges
        const uint32_t edge = uint32_t(random() % 4);
        (edge < 2 ? p.x : p.y) = edge % 2 == 0 ? 0 : size - 1;
      }
    }
    const float roughness = math::roughnessForMip(level, levels);
    // The brute force is the slow part: split the probes over the cores.
    const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> threads;
    for (unsigned w = 0; w < workers; ++w) {
      threads.emplace_back([&, w] {
        for (size_t i = w; i < picked.size(); i += workers) {
          Probe& p = picked[i];
          const glm::dvec3 n(math::cubeTexelDirection(math::CubeFace(p.face), p.x, p.y, size));
          const glm::dvec3 expected = referencePrefilter(source, n, roughness);
          const float* got = faces[p.face].at(p.x, p.y);
          for (int c = 0; c < 3; ++c) {
            const double relative = (got[c] - expected[c]) / expected[c];
            p.squared += relative * relative / 3.0;
          }
        }
      });
    }
    for (std::thread& t : threads) t.join();
    double squared = 0.0;
    for (const Probe& p : picked) squared += p.squared;
    rms[level] = std::sqrt(squared / probes);
  }
  return rms;
}

}  // namespace prism::test
