// Frame graph compile cost: linear chains and repeated diamonds of 10 .. 10,000 passes.
// Target: 1,000 passes compile in under 1 ms; 10x the passes costs at most 12x the time.
#include <benchmark/benchmark.h>

#include "mock_graph_device.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {
namespace {

struct One {
  Texture out;
};
constexpr auto kNoExecute = [](const One&, PassContext&) {};
const TextureDesc kDesc = TextureDesc::image2D(VK_FORMAT_R16G16B16A16_SFLOAT, 256, 256, 4);

// pass i samples what pass i-1 wrote and writes a texture of its own.
void declareLinear(FrameGraph& graph, int passes) {
  Texture previous;
  for (int i = 0; i < passes; ++i) {
    previous = graph
                   .addPass<One>(
                       "linear",
                       [&](Builder& b, One& d) {
                         if (previous.valid()) (void)b.read(previous, Access::SampledCompute);
                         d.out = b.write(b.create("t", kDesc), Access::StorageWriteCompute);
                         if (i + 1 == passes) b.sideEffect();
                       },
                       kNoExecute)
                   .out;
  }
}

// Diamonds of four passes: top writes x; left and right read x and write y, z; bottom
// reads y and z and writes the next diamond's input.
void declareDiamonds(FrameGraph& graph, int passes) {
  Texture input;
  for (int i = 0; i + 3 < passes || i == 0; i += 4) {
    auto pass = [&](std::initializer_list<Texture> reads) {
      return graph
          .addPass<One>(
              "diamond",
              [&](Builder& b, One& d) {
                for (Texture t : reads) {
                  if (t.valid()) (void)b.read(t, Access::SampledCompute);
                }
                d.out = b.write(b.create("t", kDesc), Access::StorageWriteCompute);
              },
              kNoExecute)
          .out;
    };
    const Texture top = pass({input});
    const Texture left = pass({top});
    const Texture right = pass({top});
    input = pass({left, right});
  }
  graph.addPass<One>(
      "present",
      [&](Builder& b, One&) {
        (void)b.read(input, Access::SampledFragment);
        b.sideEffect();
      },
      kNoExecute);
}

template <void (*Declare)(FrameGraph&, int)>
void compileOnly(benchmark::State& state) {
  test::MockGraphDevice device;
  FrameGraph graph;
  Declare(graph, int(state.range(0)));
  for (auto _ : state) {
    const Status status = graph.compile(device);
    if (!status) state.SkipWithError(status.error().message.c_str());
    benchmark::DoNotOptimize(graph.compiled().imageBarriers.data());
  }
  state.SetComplexityN(state.range(0));
  state.counters["barriers"] = double(graph.compiled().imageBarriers.size());
  state.counters["peak_MiB"] = double(graph.compiled().peakTransientBytes) / (1 << 20);
}

template <void (*Declare)(FrameGraph&, int)>
void declareAndCompile(benchmark::State& state) {
  test::MockGraphDevice device;
  FrameGraph graph;
  for (auto _ : state) {
    graph.reset();
    Declare(graph, int(state.range(0)));
    const Status status = graph.compile(device);
    if (!status) state.SkipWithError(status.error().message.c_str());
  }
  state.SetComplexityN(state.range(0));
}

BENCHMARK(compileOnly<declareLinear>)
    ->Name("compile/linear")
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);
BENCHMARK(compileOnly<declareDiamonds>)
    ->Name("compile/diamond")
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);
BENCHMARK(declareAndCompile<declareLinear>)
    ->Name("declare+compile/linear")
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

}  // namespace
}  // namespace prism::graph

BENCHMARK_MAIN();
