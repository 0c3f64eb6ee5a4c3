// Radiance HDR (.hdr, RGBE) decoding, Prism's own: Debian's stb_image loops forever on
// some truncated run-length scanlines, and HDR skies are Prism's main input. Reads the
// "#?RADIANCE" / "#?RGBE" header, FORMAT=32-bit_rle_rgbe, the usual "-Y H +X W"
// orientation, and flat or new-style run-length scanlines; every byte read is bounds
// checked, so a cut or corrupt file is an error naming the problem, never a hang.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "prism/image.hpp"
#include "prism/result.hpp"

namespace prism::image {

// True when `bytes` start like a Radiance HDR file.
bool looksLikeRadianceHdr(std::span<const uint8_t> bytes);

// Linear RGB (alpha 1). Errors say what is wrong and where ("truncated Radiance HDR:
// data ends in scanline 3 of 16"); the caller adds the path. Sizes above maxDimension
// are refused as corrupt.
Result<ImageRgba32f> decodeRadianceHdr(std::span<const uint8_t> bytes, uint32_t maxDimension);

}  // namespace prism::image
