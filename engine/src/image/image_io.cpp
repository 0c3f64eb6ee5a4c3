// Image files through OpenImageIO, as linear float RGBA.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "image/atomic_write.hpp"
#include "prism/image.hpp"
#include "try.hpp"

namespace prism {
namespace {

constexpr uint32_t kMaxDimension = 32768;  // anything larger is a corrupt header, not an image

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error{path.string() + ": " + problem};
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? "unknown error" : text;
}

Status checkWritable(const std::filesystem::path& path, const ImageRgba32f& image) {
  if (image.width == 0 || image.height == 0) return fileError(path, "cannot write an empty image");
  if (image.pixels.size() != size_t(image.width) * image.height * 4) {
    return fileError(path, "pixel buffer holds " + std::to_string(image.pixels.size()) + " floats, " +
                               std::to_string(image.width) + "x" + std::to_string(image.height) +
                               " RGBA needs " + std::to_string(size_t(image.width) * image.height * 4));
  }
  return {};
}

// `pixels` are of `pixelType`; OIIO converts them to the file's spec.format.
Status writeWithOiio(const std::filesystem::path& path, const char* format, const OIIO::ImageSpec& spec,
                     OIIO::TypeDesc pixelType, const void* pixels) {
  return image::writeAtomically(path, [&](const std::filesystem::path& temporary) -> Status {
    auto output = OIIO::ImageOutput::create(format);
    if (!output)
      return fileError(path, "no " + std::string(format) + " writer: " + trimmed(OIIO::geterror()));
    if (!output->open(temporary.string(), spec)) {
      return fileError(path, "cannot open for writing: " + trimmed(output->geterror()));
    }
    const bool written = output->write_image(pixelType, pixels);
    const bool closed = output->close();
    if (!written || !closed) return fileError(path, "write failed: " + trimmed(output->geterror()));
    return {};
  });
}

}  // namespace

ImageRgba32f ImageRgba32f::filled(uint32_t width, uint32_t height, float r, float g, float b, float a) {
  ImageRgba32f image{width, height, std::vector<float>(size_t(width) * height * 4)};
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = r;
    image.pixels[i + 1] = g;
    image.pixels[i + 2] = b;
    image.pixels[i + 3] = a;
  }
  return image;
}

float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
  return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

Result<ImageRgba32f> loadImage(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return fileError(path, "no such file");
  // Keep alpha as stored: OIIO would otherwise premultiply PNG colour on read.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) return fileError(path, "not a readable image: " + trimmed(OIIO::geterror()));

  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || uint32_t(spec.width) > kMaxDimension ||
      uint32_t(spec.height) > kMaxDimension || spec.depth > 1) {
    return fileError(path, "unsupported size " + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height) + "x" + std::to_string(spec.depth));
  }
  const int channels = spec.nchannels;
  if (channels < 1) return fileError(path, "no channels");
  const uint32_t width = uint32_t(spec.width);
  const uint32_t height = uint32_t(spec.height);
  std::vector<float> stored(size_t(width) * height * channels);
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, stored.data())) {
    return fileError(path, "cannot read pixels: " + trimmed(input->geterror()));
  }

  // Integer formats (PNG, JPG) hold sRGB-encoded values unless they say otherwise.
  const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  const bool srgb = !spec.format.is_floating_point() && colorSpace != "Linear" && colorSpace != "linear";
  auto decode = [&](float value) { return srgb ? srgbToLinear(value) : value; };

  ImageRgba32f image{width, height, std::vector<float>(size_t(width) * height * 4)};
  for (size_t pixel = 0; pixel < size_t(width) * height; ++pixel) {
    const float* source = &stored[pixel * channels];
    float* target = &image.pixels[pixel * 4];
    if (channels <= 2) {  // grey, grey + alpha
      target[0] = target[1] = target[2] = decode(source[0]);
      target[3] = channels == 2 ? source[1] : 1.0f;
    } else {
      for (int c = 0; c < 3; ++c) target[c] = decode(source[c]);
      target[3] = channels >= 4 ? source[3] : 1.0f;  // alpha is never sRGB-encoded
    }
  }
  return image;
}

Status writeExr(const std::filesystem::path& path, const ImageRgba32f& image, ExrPixelType pixelType) {
  PRISM_TRY(checkWritable(path, image));
  OIIO::ImageSpec spec(int(image.width), int(image.height), 4,
                       pixelType == ExrPixelType::Half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.attribute("compression", "zip");
  return writeWithOiio(path, "openexr", spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
}

Status writePng(const std::filesystem::path& path, const ImageRgba32f& image) {
  PRISM_TRY(checkWritable(path, image));
  std::vector<uint8_t> encoded(image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float value = std::clamp(image.pixels[i], 0.0f, 1.0f);
    const float stored = (i % 4 == 3) ? value : linearToSrgb(value);
    encoded[i] = uint8_t(std::lround(stored * 255.0f));
  }
  OIIO::ImageSpec spec(int(image.width), int(image.height), 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // colour is not premultiplied by alpha
  return writeWithOiio(path, "png", spec, OIIO::TypeDesc::UINT8, encoded.data());
}

}  // namespace prism
