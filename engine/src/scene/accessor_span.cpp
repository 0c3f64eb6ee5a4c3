#include "prism/scene/accessor_span.hpp"

namespace prism::scene {

AccessorSpan accessorSpan(uint64_t byteOffset, uint64_t count, uint64_t byteStride, uint64_t elementBytes,
                          uint64_t viewBytes, std::string& problem) {
  const uint64_t stride = byteStride != 0 ? byteStride : elementBytes;
  const auto describe = [&] {
    return std::to_string(count) + " elements of " + std::to_string(elementBytes) + " bytes (stride " +
           std::to_string(stride) + ") from offset " + std::to_string(byteOffset);
  };
  if (count == 0) {
    problem = "accessor has no elements";
    return {};
  }
  if (elementBytes == 0 || stride < elementBytes) {
    problem = describe() + ": the stride is smaller than an element";
    return {};
  }
  // The last element's end, byteOffset + stride (count - 1) + elementBytes, step by step.
  uint64_t steps = 0, end = 0;
  if (__builtin_mul_overflow(stride, count - 1, &steps) ||
      __builtin_add_overflow(steps, elementBytes, &end) || __builtin_add_overflow(end, byteOffset, &end) ||
      end > viewBytes) {
    problem = describe() + " run past the buffer view's " + std::to_string(viewBytes) + " bytes";
    return {};
  }
  return {byteOffset, stride, count};
}

}  // namespace prism::scene
