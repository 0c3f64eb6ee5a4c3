#pragma once
// Checks a JPEG's structure for what Debian's stb_image (2022-09-08) would decode unsafely,
// before stb_image sees it (both found by the fuzzer, tests/fuzz).
#include <cstdint>
#include <span>
#include <string>

namespace prism::image {

// Why the JPEG must not be decoded ("corrupt JPEG: ..."), or "" when the screen finds
// nothing: a Huffman table of more than 256 codes (stb_image writes past the table), or a
// scan that decodes with a Huffman table no DHT segment defined (stb_image reads an
// uninitialised table and indexes past its values).
std::string unsafeJpegStructure(std::span<const uint8_t> bytes);

}  // namespace prism::image
