#include "image/exr_header_screen.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>

#include "image/image_limits.hpp"

namespace prism::image {
namespace {

// Bytes OpenEXR 3.1 reads for each fixed-size attribute type, whatever its size field says.
const std::map<std::string, uint64_t>& fixedSizes() {
  static const std::map<std::string, uint64_t> sizes = {{"box2i", 16},
                                                        {"box2f", 16},
                                                        {"chromaticities", 32},
                                                        {"compression", 1},
                                                        {"deepImageState", 1},
                                                        {"double", 8},
                                                        {"envmap", 1},
                                                        {"float", 4},
                                                        {"int", 4},
                                                        {"keycode", 28},
                                                        {"lineOrder", 1},
                                                        {"m33f", 36},
                                                        {"m33d", 72},
                                                        {"m44f", 64},
                                                        {"m44d", 128},
                                                        {"rational", 8},
                                                        {"tiledesc", 9},
                                                        {"timecode", 8},
                                                        {"v2i", 8},
                                                        {"v2f", 8},
                                                        {"v2d", 16},
                                                        {"v3i", 12},
                                                        {"v3f", 12},
                                                        {"v3d", 24}};
  return sizes;
}

class HeaderReader {
 public:
  explicit HeaderReader(const std::filesystem::path& path) : in_(path, std::ios::binary) {
    std::error_code error;
    size_ = std::filesystem::file_size(path, error);
    if (error) in_.setstate(std::ios::failbit);
  }
  bool ok() const { return bool(in_); }
  uint64_t left() { return size_ - std::min<uint64_t>(size_, uint64_t(in_.tellg())); }
  // A null-terminated name of at most 255 characters.
  bool name(std::string& out) {
    out.clear();
    for (char c; in_.get(c);) {
      if (c == '\0') return true;
      if (out.size() == 255) return false;
      out += c;
    }
    return false;
  }
  bool u32(uint64_t& out) {
    uint8_t b[4];
    if (!in_.read(reinterpret_cast<char*>(b), 4)) return false;
    out = uint64_t(b[0]) | uint64_t(b[1]) << 8 | uint64_t(b[2]) << 16 | uint64_t(b[3]) << 24;
    return true;
  }
  bool skip(uint64_t bytes) {
    if (bytes > left()) return false;
    in_.seekg(std::streamoff(bytes), std::ios::cur);
    return bool(in_);
  }
  int peek() { return in_.peek(); }

 private:
  std::ifstream in_;
  uint64_t size_ = 0;
};

// A name from the file as it may appear in a message: bytes outside printable ASCII as '?'.
std::string printable(std::string name) {
  for (char& c : name) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return name;
}

std::string claimTooLarge(const std::string& attribute, uint64_t claimed, uint64_t left) {
  return "corrupt OpenEXR header: attribute '" + printable(attribute) + "' claims " +
         std::to_string(claimed) + " bytes, the file has " + std::to_string(left) + " left";
}

// Reads one attribute's value as OpenEXR does; "" when it fits the file.
std::string readValue(HeaderReader& in, const std::string& attribute, const std::string& type,
                      uint64_t size) {
  if (type == "box2i" && attribute == "dataWindow") {
    // OpenEXR sizes its line buffers by the data window when the file is opened: a window
    // past what Prism reads is refused first (found by the fuzzer: 2,162,944 wide).
    uint64_t corners[4];
    for (uint64_t& corner : corners) {
      if (!in.u32(corner)) return "truncated OpenEXR header: attribute 'dataWindow'";
    }
    const int64_t width = int64_t(int32_t(corners[2])) - int32_t(corners[0]) + 1;
    const int64_t height = int64_t(int32_t(corners[3])) - int32_t(corners[1]) + 1;
    if (width <= 0 || height <= 0 || width > kMaxDimension || height > kMaxDimension ||
        uint64_t(width) * uint64_t(height) > kMaxImagePixels) {
      return "corrupt OpenEXR header: a data window of " + std::to_string(width) + "x" +
             std::to_string(height) + " (Prism reads up to " + std::to_string(kMaxDimension) +
             " a side and " + std::to_string(kMaxImagePixels) + " pixels)";
    }
    return "";
  }
  if (const auto fixed = fixedSizes().find(type); fixed != fixedSizes().end()) {
    return in.skip(fixed->second) ? "" : claimTooLarge(attribute, fixed->second, in.left());
  }
  if (type == "chlist") {  // channels up to an empty name, each a name and 16 bytes
    for (std::string channel;;) {
      if (!in.name(channel))
        return "corrupt OpenEXR header: a channel name in '" + printable(attribute) + "' does not end";
      if (channel.empty()) return "";
      if (!in.skip(16)) return "truncated OpenEXR header: channel '" + printable(channel) + "'";
    }
  }
  if (type == "preview") {  // width, height, then RGBA8 pixels
    uint64_t width = 0, height = 0;
    if (!in.u32(width) || !in.u32(height))
      return "truncated OpenEXR header: attribute '" + printable(attribute) + "'";
    const uint64_t pixels = width * height * 4;
    return in.skip(pixels) ? "" : claimTooLarge(attribute, pixels, in.left());
  }
  // string, stringvector, floatvector, idmanifest and unknown (opaque) types: by size.
  return in.skip(size) ? "" : claimTooLarge(attribute, size, in.left());
}

}  // namespace

std::string corruptExrHeader(const std::filesystem::path& path) {
  HeaderReader in(path);
  if (!in.ok()) return "cannot open for reading";
  uint64_t magic = 0, version = 0;
  if (!in.u32(magic) || !in.u32(version)) return "truncated OpenEXR file: no header";
  const bool multipart = (version & 0x1000) != 0;
  for (std::string attribute, type;;) {
    if (!in.name(attribute)) return "corrupt OpenEXR header: an attribute name does not end";
    if (attribute.empty()) {
      // The end of a header; a multi-part file's headers end with an empty one.
      if (!multipart || in.peek() == 0) return "";
      continue;
    }
    uint64_t size = 0;
    if (!in.name(type)) return "corrupt OpenEXR header: attribute '" + printable(attribute) + "' has no type";
    if (!in.u32(size)) return "truncated OpenEXR header: attribute '" + printable(attribute) + "'";
    if (const std::string problem = readValue(in, attribute, type, size); !problem.empty()) return problem;
  }
}

}  // namespace prism::image
