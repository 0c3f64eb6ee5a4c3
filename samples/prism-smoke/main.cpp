// prism-smoke: the foundation's end-to-end check on any machine. Creates a headless
// context, draws the smoke triangle with dynamic rendering and writes it as a PNG.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "prism/context.hpp"
#include "prism/image.hpp"
#include "prism/passes/debug_triangle.hpp"

namespace {

constexpr const char* kUsage =
    "usage: prism-smoke [--out DIR] [--size N] [--device NAME] [--validation]\n"
    "  Draws Prism's smoke triangle headless and writes DIR/prism-smoke.png.\n"
    "  --out DIR      output folder (default: out)\n"
    "  --size N       image width and height, 16..4096 (default: 256)\n"
    "  --device NAME  'lavapipe' or part of a device name (default: $PRISM_DEVICE or first)\n"
    "  --validation   enable Vulkan validation; any message makes the run fail\n";

struct Options {
  std::filesystem::path out = "out";
  uint32_t size = 256;
  std::string device;
  bool validation = false;
};

prism::Result<Options> parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--validation") {
      options.validation = true;
    } else if (arg == "--out" || arg == "--device" || arg == "--size") {
      const char* text = value();
      if (text == nullptr) return prism::Error{arg + " needs a value"};
      if (arg == "--out") options.out = text;
      if (arg == "--device") options.device = text;
      if (arg == "--size") {
        char* end = nullptr;
        const long size = std::strtol(text, &end, 10);
        if (*end != '\0' || size < 16 || size > 4096) {
          return prism::Error{"--size " + std::string(text) + ": expected a whole number from 16 to 4096"};
        }
        options.size = uint32_t(size);
      }
    } else {
      return prism::Error{"unknown argument '" + arg + "'"};
    }
  }
  return options;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "prism-smoke: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = parse(argc, argv);
  if (!options) return fail(options.error().message + "\n" + kUsage);

  auto context =
      prism::Context::createHeadless({.validation = options->validation, .device = options->device});
  if (!context) return fail(context.error().message);
  const prism::DeviceInfo& device = context->deviceInfo();
  std::fprintf(stderr, "prism-smoke: device %s (%s %s)\n", device.name.c_str(), device.driverName.c_str(),
               device.driverInfo.c_str());

  const auto image = prism::passes::drawDebugTriangle(*context, {options->size, options->size});
  if (!image) return fail(image.error().message);
  const prism::ValidationReport report = context->validationReport();
  for (const std::string& message : report.messages) std::fprintf(stderr, "%s\n", message.c_str());
  if (report.errors + report.warnings > 0) return fail("validation reported problems; no output written");

  std::error_code error;
  std::filesystem::create_directories(options->out, error);
  if (error) return fail(options->out.string() + ": cannot create folder: " + error.message());
  const std::filesystem::path path = options->out / "prism-smoke.png";
  if (auto written = prism::writePng(path, *image); !written) return fail(written.error().message);
  std::fprintf(stderr, "prism-smoke: wrote %s\n", path.string().c_str());
  return 0;
}
