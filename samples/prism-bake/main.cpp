// prism-bake: captures the built-in scene (or a glTF scene, or converts an environment
// image) into a cube and bakes what a forward shader needs: the GGX specular chain, the
// irradiance cube, SH9 coefficients and the BRDF LUT. Every output goes to a temporary
// folder first and is moved into --out only when all of them were written.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "bake_folder.hpp"
#include "cli_args.hpp"
#include "guarded_main.hpp"
#include "interrupts.hpp"
#include "prism/image/cube_faces.hpp"
#include "prism/image/ktx2.hpp"
#include "prism/render/probe_bake.hpp"
#include "prism/try.hpp"

namespace {

namespace fs = std::filesystem;
using prism::bake::Settings;
using prism::bake::Source;

constexpr const char* kUsage =
    "usage: prism-bake [--env FILE [--layout equirect|sphere] | --faces px,nx,py,ny,pz,nz |\n"
    "                   --scene default|FILE.gltf|FILE.glb [--probe X,Y,Z]] [--size N]\n"
    "                  [--irradiance-size N] [--samples N] [--non-finite error|zero] [--out DIR]\n"
    "                  [--extract-sun] [--asset-root DIR] [--device NAME] [--validation]\n"
    "  One source: a scene's capture (with no source, the built-in scene's probe), an\n"
    "  environment image or six face images (their size is the cube's: no --size). Writes\n"
    "  into DIR (default: out):\n"
    "  environment.exr, specular.ktx2, specular_mip<N>.exr, irradiance.exr, irradiance.ktx2,\n"
    "  sh9.json, brdf_lut.exr, bake.json and tonemapped previews (preview_*.png). Exit code 0\n"
    "  only on success. DIR shows the old complete bake or the new one, whatever happens: each\n"
    "  output is a link into DIR/.prism-bake/current, one set swapped in by one rename;\n"
    "  on failure or a signal DIR keeps its old bake. Every specular level is an exact-where-it-matters\n"
    "  quadrature over the environment's tiles; --samples N: the smooth levels by filtered\n"
    "  importance sampling instead, N samples at level 1 (each level after doubles them, up\n"
    "  to 4x): faster, noisier.\n"
    "  Source texels: negative radiance is clamped to 0 (counted); NaN or infinity is an error\n"
    "  unless --non-finite zero replaces them with 0 (counted). Radiance is float32 throughout.\n"
    "  glTF uris must stay inside the glTF's folder, or inside --asset-root DIR.\n"
    "  --extract-sun (equirect --env): the sun becomes a directional light of its angular size\n"
    "  (sun.json, with a KHR_lights_punctual light), the environment is the rest, prefiltered;\n"
    "  an environment with no sun is an error naming why.\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "prism-bake: %s\n", message.c_str());
  return 1;
}

struct Options {
  Settings settings;
  fs::path out = "out";
  std::string device;
  bool validation = false;
};

prism::Result<Options> parse(int argc, char** argv) {
  Options options;
  Settings& settings = options.settings;
  std::string layout = "equirect";
  prism::cli::Flags flags(
      {"--help", "-h", "--validation", "--extract-sun"},
      {"--env", "--layout", "--faces", "--scene", "--probe", "--size", "--irradiance-size", "--samples",
       "--non-finite", "--asset-root", "--out", "--device"});
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    PRISM_TRY(flags.accept(argc, argv, i));
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (flag == "--validation") {
      options.validation = true;
      continue;
    }
    if (flag == "--extract-sun") {
      settings.extractSun = prism::SunExtraction{};
      continue;
    }
    const char* value = argv[++i];
    if (flag == "--env") {
      settings.input = value;
    } else if (flag == "--layout") {
      layout = value;
      if (layout != "equirect" && layout != "sphere")
        return prism::Error{"--layout " + layout + ": expected equirect or sphere"};
    } else if (flag == "--faces") {
      PRISM_TRY_ASSIGN(const auto faces, prism::cli::list(flag, value, 6, "files (px,nx,py,ny,pz,nz)"));
      std::copy(faces.begin(), faces.end(), settings.faces.begin());
      settings.source = Source::Faces;
    } else if (flag == "--scene") {
      settings.source = std::string(value) == "default" ? Source::DefaultScene : Source::GltfScene;
      if (settings.source == Source::GltfScene) settings.input = value;
    } else if (flag == "--probe") {
      PRISM_TRY_ASSIGN(settings.probe, prism::cli::vector3(flag, value));
    } else if (flag == "--size") {
      PRISM_TRY_ASSIGN(settings.size, prism::cli::wholeNumber(flag, value, 4, 4096));
    } else if (flag == "--irradiance-size") {
      PRISM_TRY_ASSIGN(settings.irradianceSize, prism::cli::wholeNumber(flag, value, 1, 256));
    } else if (flag == "--samples") {
      PRISM_TRY_ASSIGN(settings.samples, prism::cli::wholeNumber(flag, value, 1, 65536));
    } else if (flag == "--non-finite") {
      PRISM_TRY_ASSIGN(settings.nonFinite, prism::cli::nonFinitePolicy(flag, value));
    } else if (flag == "--asset-root") {
      settings.assetRoot = value;
    } else if (flag == "--out") {
      options.out = value;
    } else if (flag == "--device") {
      options.device = value;
    }
  }
  // One source: the scene (default or glTF), an environment image or six faces.
  PRISM_TRY(flags.exclusive("--env", "--faces", "are two sources: pick one"));
  PRISM_TRY(flags.exclusive("--scene", "--env", "are two sources: pick one"));
  PRISM_TRY(flags.exclusive("--scene", "--faces", "are two sources: pick one"));
  PRISM_TRY(flags.needs("--layout", "--env", "it says how the environment image is laid out"));
  PRISM_TRY(flags.exclusive("--probe", "--env", "do not go together: --probe places a scene's capture"));
  PRISM_TRY(flags.exclusive("--probe", "--faces", "do not go together: --probe places a scene's capture"));
  PRISM_TRY(flags.exclusive("--size", "--faces", "do not go together: the faces' own size is the cube's"));
  if (flags.given("--non-finite") && !flags.given("--env") && !flags.given("--faces"))
    return prism::Error{
        "--non-finite goes with --env or --faces: it says what their NaN and infinite texels do"};
  if (flags.given("--asset-root") && settings.source != Source::GltfScene)
    return prism::Error{"--asset-root goes with a glTF --scene: nothing else reads glTF uris"};
  if (flags.given("--extract-sun") && (!flags.given("--env") || layout != "equirect"))
    return prism::Error{"--extract-sun goes with an equirect --env: the sun is found in its texels"};
  if (flags.given("--env")) settings.source = layout == "sphere" ? Source::SphereMap : Source::Equirect;
  return options;
}

// The length of the valid UTF-8 sequence at text[at], 0 if none starts there.
size_t utf8Length(std::string_view text, size_t at) {
  const auto byte = [&](size_t i) { return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u; };
  const unsigned lead = byte(at);
  if (lead < 0x80) return 1;
  // The second byte's range per lead (overlongs, surrogates and past U+10FFFF excluded).
  unsigned length = 0, low = 0x80, high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    low = lead == 0xE0 ? 0xA0 : 0x80;
    high = lead == 0xED ? 0x9F : 0xBF;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    low = lead == 0xF0 ? 0x90 : 0x80;
    high = lead == 0xF4 ? 0x8F : 0xBF;
  }
  if (length == 0 || byte(at + 1) < low || byte(at + 1) > high) return 0;
  for (unsigned i = 2; i < length; ++i)
    if (byte(at + i) < 0x80 || byte(at + i) > 0xBF) return 0;
  return length;
}

// A JSON string literal of `text`: quotes, backslashes and control characters escaped
// (paths and device names may hold any of them), and bytes that are not UTF-8 (a path
// may hold any byte; JSON is UTF-8) written as U+FFFD.
std::string jsonString(std::string_view text) {
  std::string quoted = "\"";
  for (size_t at = 0; at < text.size();) {
    const char c = text[at];
    const size_t length = utf8Length(text, at);
    if (length == 0) {
      quoted += "\\ufffd";
      ++at;
      continue;
    }
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      quoted += escaped;
    } else {
      quoted.append(text.substr(at, length));
    }
    at += length;
  }
  return quoted + '"';
}

prism::Result<std::string> shJson(const prism::math::Sh9& sh) {
  for (const glm::dvec3& c : sh.coefficients) {
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
      return prism::Error{"sh9.json: the coefficients are not finite: not written"};
  }
  std::ostringstream json;
  json << "{\n  \"basis\": \"real spherical harmonics, L_lm = integral of L Y_lm; order Y00, Y1-1, Y10, Y11, "
          "Y2-2, Y2-1, Y20, Y21, Y22\",\n  \"coefficients\": [";
  for (int i = 0; i < 9; ++i) {
    const auto& c = sh.coefficients[i];
    json << (i ? ", " : "") << "[" << c.x << ", " << c.y << ", " << c.z << "]";
  }
  json << "]\n}\n";
  return json.str();
}

// The files of the staged set, sorted (bake.json lists them: the set a reader may trust).
std::vector<std::string> stagedFiles(const fs::path& staging) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(staging)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string bakeJson(const Options& options, const prism::bake::Results& results, const std::string& device,
                     const std::vector<std::string>& files) {
  const Settings& s = options.settings;
  const char* sources[] = {"default scene", "glTF scene", "equirect", "sphere map", "faces"};
  std::ostringstream json;
  json << "{\n  \"device\": " << jsonString(device) << ",\n  \"settings\": {\"source\": \""
       << sources[int(s.source)] << "\", \"input\": " << jsonString(s.input.string())
       << ", \"size\": " << results.environment.size << ", \"irradianceSize\": " << s.irradianceSize
       << ", \"smoothLevels\": "
       << (s.samples ? "\"filtered importance sampling\", \"samples\": " + std::to_string(*s.samples)
                     : "\"tile quadrature\"")
       << ", \"specularLevels\": " << results.specular.size() << "},\n  \"timingsMs\": {";
  for (size_t i = 0; i < results.timings.size(); ++i) {
    json << (i ? ", " : "") << jsonString(results.timings[i].stage) << ": "
         << results.timings[i].milliseconds;
  }
  json << "},\n  \"gpuPassMs\": {";
  for (size_t i = 0; i < results.gpuPasses.size(); ++i) {
    json << (i ? ", " : "") << jsonString(results.gpuPasses[i].stage) << ": "
         << results.gpuPasses[i].milliseconds;
  }
  json << "},\n  \"peakDeviceBytes\": " << results.peakDeviceBytes << ",\n  \"files\": [";
  for (size_t i = 0; i < files.size(); ++i) json << (i ? ", " : "") << jsonString(files[i]);
  json << ", \"bake.json\"]\n}\n";
  return json.str();
}

prism::Status writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) return prism::Error{path.string() + ": write failed"};
  return {};
}

// Writes every output but bake.json, the files spread over the cores (EXR and PNG
// compression is most of the time).
prism::Status writeOutputs(const fs::path& dir, const fs::path& out, const prism::bake::Results& results,
                           const std::atomic<int>& interrupted) {
  using prism::ExrPixelType;
  std::vector<std::function<prism::Status()>> jobs = {
      [&] { return prism::writeExrCube(dir / "environment.exr", results.environment, ExrPixelType::Float); },
      [&] { return prism::writeKtx2Cube(dir / "specular.ktx2", results.specular); },
      [&] { return prism::writeExrCube(dir / "irradiance.exr", results.irradiance, ExrPixelType::Float); },
      [&] { return prism::writeKtx2Cube(dir / "irradiance.ktx2", {results.irradiance}); },
      [&] {
        auto json = shJson(results.sh);
        return json ? writeText(dir / "sh9.json", *json) : prism::Status(json.error());
      },
      [&] { return prism::writeExr(dir / "brdf_lut.exr", results.brdfLut, ExrPixelType::Half); },
      [&] {
        return results.sun ? writeText(dir / "sun.json", prism::sunJson(*results.sun)) : prism::Status();
      },
      // Previews for people: tonemapped PNGs.
      [&] {
        return prism::writePng(dir / "preview_environment.png", prism::cubeCrossPreview(results.environment));
      },
      [&] {
        return prism::writePng(dir / "preview_specular.png", prism::levelStripPreview(results.specular));
      },
      [&] {
        return prism::writePng(dir / "preview_irradiance.png", prism::cubeCrossPreview(results.irradiance));
      },
  };
  for (size_t level = 0; level < results.specular.size(); ++level) {
    jobs.push_back([&, level] {
      return prism::writeExrCube(dir / ("specular_mip" + std::to_string(level) + ".exr"),
                                 results.specular[level], ExrPixelType::Float);
    });
  }
  std::vector<prism::Status> statuses(jobs.size());
  std::atomic<size_t> next = 0;
  const auto work = [&] {
    for (size_t job = next++; job < jobs.size() && interrupted == 0; job = next++)
      statuses[job] = jobs[job]();
  };
  std::vector<std::thread> workers;
  try {
    for (unsigned w = 1; w < std::max(2u, std::thread::hardware_concurrency()); ++w)
      workers.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer threads than asked (a process or memory limit): this one does the rest.
  }
  work();
  for (std::thread& worker : workers) worker.join();
  if (interrupted != 0) {
    return prism::Error{prism::cli::interruption(interrupted) + " while writing the bake into " +
                        out.string() + ": nothing was moved in"};
  }
  for (prism::Status& status : statuses) {
    if (!status) return status;
  }
  return {};
}

void progress(const std::string& line) { std::fprintf(stderr, "prism-bake: %s\n", line.c_str()); }

}  // namespace

namespace {
int toolMain(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  auto options = parse(argc, argv);
  if (!options) return fail(options.error().message);

  auto created =
      prism::Context::createHeadless({.validation = options->validation, .device = options->device});
  if (!created) return fail(created.error().message);
  std::optional<prism::Context> context(std::move(*created));
  const std::string deviceName = context->deviceInfo().name;
  progress("device " + deviceName);
  const double contextMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  auto results = prism::bake::run(*context, options->settings, progress);
  if (!results) return fail(results.error().message);
  prism::cli::printWarnings("prism-bake", results->repairs);
  results->timings.insert(results->timings.begin(), {"context", contextMs});
  const prism::ValidationReport report = context->validationReport();
  for (const std::string& message : report.messages) std::fprintf(stderr, "%s\n", message.c_str());
  if (report.errors + report.warnings > 0) return fail("validation reported problems; nothing written");
  // The results are on the CPU: the device's memory and the driver go before the files
  // are written, so their peaks do not add up (a 256 bake's peak RSS: 189 -> 155 MB).
  context.reset();

  // Everything into this run's staging folder, committed as one set (bake_folder.hpp).
  const std::atomic<int>& interrupted = prism::cli::catchInterrupts();
  auto folder = BakeFolder::stage(options->out);
  if (!folder) return fail(folder.error().message);
  progress("writing " + options->out.string());
  const auto writeStart = std::chrono::steady_clock::now();
  auto written = writeOutputs(folder->staging(), options->out, *results, interrupted);
  results->timings.push_back(
      {"write",
       std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - writeStart).count()});
  if (written) {
    written = writeText(folder->staging() / "bake.json",
                        bakeJson(*options, *results, deviceName, stagedFiles(folder->staging())));
  }
  if (written) written = folder->commit();
  if (!written) {
    // Name the file where it was going, not the staging folder it was written in.
    std::string message = written.error().message;
    for (size_t at; (at = message.find(folder->staging().string())) != std::string::npos;)
      message.replace(at, folder->staging().string().size(), options->out.string());
    return fail(message);
  }
  const double totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  progress("done in " + std::to_string(int(totalMs)) + " ms");
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return prism::cli::guardedMain("prism-bake", argc, argv, toolMain); }
