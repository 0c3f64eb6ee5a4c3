#include "image/cube_faces.hpp"

#include <string>

#include "try.hpp"

namespace prism {

Result<CubeRgba32f> cubeFromFaces(std::array<ImageRgba32f, 6> faces,
                                  const std::array<std::string, 6>& names) {
  static constexpr const char* kFaceNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  CubeRgba32f cube;
  cube.size = faces[0].width;
  for (int face = 0; face < 6; ++face) {
    const ImageRgba32f& image = faces[face];
    const std::string label = names[face] + " (" + kFaceNames[face] + " face)";
    if (image.width == 0 || image.width != image.height) {
      return Error{label + ": a cube face must be square, this one is " + std::to_string(image.width) + "x" +
                   std::to_string(image.height)};
    }
    if (image.width != cube.size) {
      return Error{label + ": is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   ", but " + names[0] + " (+X face) is " + std::to_string(cube.size) + "x" +
                   std::to_string(cube.size)};
    }
    cube.faces[face] = std::move(faces[face]);
  }
  return cube;
}

Result<CubeRgba32f> loadCubeFaces(const std::array<std::filesystem::path, 6>& paths) {
  std::array<ImageRgba32f, 6> faces;
  std::array<std::string, 6> names;
  for (int face = 0; face < 6; ++face) {
    PRISM_TRY_ASSIGN(faces[face], loadImage(paths[face]));
    names[face] = paths[face].string();
  }
  return cubeFromFaces(std::move(faces), names);
}

}  // namespace prism
