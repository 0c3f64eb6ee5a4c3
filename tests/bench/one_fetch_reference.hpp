// The fixed reference the forward bench measures every pass against: a fullscreen pass
// that samples a cube once a pixel (shaders/bench_one_fetch.frag) into the forward pass's
// colour format. Nothing in Prism's passes changes it, so a ratio to it moves only when
// the pass measured does.
#pragma once

#include <memory>

#include <glm/mat4x4.hpp>

#include "prism/context.hpp"
#include "prism/image.hpp"

namespace prism::bench {

class OneFetchReference {
 public:
  // Uploads `environment` once; every measure samples it.
  static Result<OneFetchReference> create(Context& context, const CubeRgba32f& environment);
  // The reference pass's GPU time (ms) at width x height along the view rays of a camera
  // (its inverse view-projection). Its target is kept from one call to the next (the
  // first call at a size also pays for the memory's first touch: warm up with one).
  Result<double> measure(const glm::mat4& inverseViewProjection, uint32_t width, uint32_t height) const;

 private:
  struct Impl;  // layout, pipeline, sampler, the cube, the graph's resources
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::bench
