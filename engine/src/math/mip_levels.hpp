// How many mip levels a full chain has: halving down to one texel.
#pragma once

#include <cstdint>

namespace prism::math {

// 256 -> 9 (256, 128, ..., 1); 1 -> 1.
constexpr uint32_t fullMipCount(uint32_t largestExtent) {
  uint32_t mips = 1;
  while ((largestExtent >> mips) > 0) ++mips;
  return mips;
}

}  // namespace prism::math
