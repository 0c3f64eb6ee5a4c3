// A small real frame for lifetime, budget and soak checks: FillPattern writes a transient
// size x size RGBA32_UINT image (placed in a graph heap), a copy pass reads its top-left
// corner (up to 64 x 64) into a host buffer, checked texel by texel against the CPU pattern.
#pragma once

#include <functional>

#include "passes/fill_pattern.hpp"
#include "prism/graph/graph_resources.hpp"

namespace prism::test {

class PatternFrame {
 public:
  static Result<PatternFrame> create(Context& context);

  // Records the compiled graph and waits for it: by default a one-shot submission of
  // Prism's own (headless contexts); a host records into its command buffer and submits.
  using Executor = std::function<Status(graph::FrameGraph&, graph::GraphResources&)>;

  // Declares, compiles and runs the frame, then checks the texels: the first error of any
  // step, named.
  Status run(Context& context, graph::GraphResources& resources, uint32_t size, uint32_t seed,
             const Executor& execute = {}) const;

 private:
  explicit PatternFrame(passes::FillPattern fill) : fill_(std::move(fill)) {}
  passes::FillPattern fill_;
};

}  // namespace prism::test
