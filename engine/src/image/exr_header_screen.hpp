#pragma once
// Checks an OpenEXR file's headers before OpenEXR reads them. OpenEXR (prebuilt, not
// instrumented by the fuzz build) allocates what an attribute claims before reading it:
// found by the fuzzer, a 143-byte file claiming an 825 MB string, and headers whose
// typed attributes are read past their size fields into garbage that claims 2 GiB.
#include <filesystem>
#include <string>

namespace prism::image {

// Why the headers must not reach OpenEXR ("corrupt OpenEXR header: ..."), or "". Walks
// the attributes as OpenEXR 3.1 reads them: fixed-size types by their size, channel lists
// up to their terminating empty name, previews by their width and height, everything
// else by its size field; each claim is checked against the bytes the file has left.
std::string corruptExrHeader(const std::filesystem::path& path);

}  // namespace prism::image
