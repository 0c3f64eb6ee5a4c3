// What an image file may claim before Prism allocates for it.
#pragma once

#include <cstdint>

namespace prism::image {

// The most pixels (16384 x 8192, 2 GiB as RGBA32F): a header claiming more is refused
// before anything is allocated (found by the fuzzer: a tiny EXR claiming 30,000 x 30,000
// took 14 GiB).
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 27;

// The most pixels a side: anything larger is a corrupt header, not an image (a window of
// 2^27 x 1 passed the pixel count, and OpenEXR sized a 2 GiB line buffer for it; found by
// the fuzzer).
inline constexpr uint32_t kMaxDimension = 32768;

}  // namespace prism::image
