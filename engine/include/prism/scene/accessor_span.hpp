// Where a glTF accessor's elements lie in its buffer view, with every offset, stride and
// count product checked for overflow (a byteOffset near 2^64 once wrapped the check into
// an out-of-bounds read; a count of 2^62 + 1 passed it and then failed to allocate). For
// Prism's glTF loader and any host that reads glTF buffers itself.
#pragma once

#include <cstdint>
#include <string>

namespace prism::scene {

struct AccessorSpan {
  uint64_t offset = 0;  // of the first element, from the view's start
  uint64_t stride = 0;  // bytes from one element to the next
  uint64_t count = 0;
};

// `count` elements of `elementBytes` each, `byteStride` apart (0: packed), from
// `byteOffset` inside a view of `viewBytes`. An accessor that does not fit gets `problem`
// saying why and a span of no elements.
AccessorSpan accessorSpan(uint64_t byteOffset, uint64_t count, uint64_t byteStride, uint64_t elementBytes,
                          uint64_t viewBytes, std::string& problem);

// Whether bytes [offset, offset + length) lie inside `size` bytes, without overflow.
constexpr bool rangeFits(uint64_t offset, uint64_t length, uint64_t size) {
  return offset <= size && length <= size - offset;
}

}  // namespace prism::scene
