// What a glTF must pass before and right after parsing, so that no file can exhaust the
// stack, memory or time of the loader: its JSON nesting (tinygltf's parser recurses:
// 200,000 nested '[' in extras overflowed the stack), the node graph (glTF requires a
// forest: 40 nodes listing the next one twice each made 2^40 instances) and the
// extensions it requires (the spec: loading fails when one is not implemented).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace prism::scene {

inline constexpr int kMaxJsonDepth = 64;           // real glTF nests about 8 deep
inline constexpr size_t kMaxInstances = 1u << 20;  // mesh instances a scene may make

// Why `json` nests objects and arrays deeper than kMaxJsonDepth; empty when it does not.
std::string jsonNestingProblem(std::string_view json);
// The JSON chunk of a GLB (empty when it has none: tinygltf then names the problem).
std::string_view glbJson(const std::vector<unsigned char>& bytes);

// Why the nodes are not a forest (a node with two parents, a scene root with a parent or
// listed twice); empty when they are.
std::string nodeForestProblem(const tinygltf::Model& model);

// tinygltf's image decoder, replaced: every image through image::decodePngOrJpeg, its
// pixels taken from `userData`, a uint64_t pixel budget shared by the file's images.
bool decodeScreenedImage(tinygltf::Image* image, int index, std::string* error, std::string* warning,
                         int width, int height, const unsigned char* bytes, int size, void* userData);

// The glTF extensions Prism implements, and why `model` requires one it does not.
const std::vector<std::string>& supportedExtensions();
std::string requiredExtensionsProblem(const tinygltf::Model& model);

}  // namespace prism::scene
