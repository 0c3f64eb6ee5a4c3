#include "passes/scene_imports.hpp"

#include <algorithm>
#include <string>

namespace prism::passes {
namespace {

graph::Buffer readImport(graph::Builder& b, const char* name, const SceneBuffer& buffer,
                         const SceneView& scene, graph::Access access) {
  graph::ImportedBuffer imported;
  imported.buffer = buffer.buffer;
  imported.desc = {buffer.size};
  imported.usage = accessInfo(access).bufferUsage;
  imported.entry = scene.bufferState;
  imported.readOnly = true;
  return b.read(b.importBuffer(name, imported), access);
}

// Why `scene`'s buffers are too small for what its draws read; empty when they are not.
// (A host's view with room for one transform and four draws once drew with no error.)
std::string sizeProblem(const SceneView& scene, bool withLighting) {
  const auto tooSmall = [](const char* what, VkDeviceSize size, VkDeviceSize needed) {
    return what + std::string(" holds ") + std::to_string(size) + " bytes; the draws read " +
           std::to_string(needed);
  };
  uint64_t lastIndex = 0;
  uint32_t materials = 0;
  for (const Draw& draw : scene.draws) {
    lastIndex = std::max(lastIndex, uint64_t(draw.firstIndex) + draw.indexCount);
    materials = std::max(materials, draw.material + 1);
  }
  if (scene.indices.size < lastIndex * sizeof(uint32_t))
    return tooSmall("SceneView::indices", scene.indices.size, lastIndex * sizeof(uint32_t));
  if (scene.materials.size < (materials - 1) * scene.materialStride + sizeof(GpuMaterial))
    return tooSmall("SceneView::materials", scene.materials.size,
                    (materials - 1) * scene.materialStride + sizeof(GpuMaterial));
  if (scene.materialInfo.size() < materials)
    return "SceneView::materialInfo has " + std::to_string(scene.materialInfo.size()) +
           " entries; the draws use " + std::to_string(materials) + " materials";
  if (!withLighting) return {};
  if (scene.drawTransforms.size < scene.draws.size() * sizeof(GpuDrawTransform))
    return tooSmall("SceneView::drawTransforms", scene.drawTransforms.size,
                    scene.draws.size() * sizeof(GpuDrawTransform));
  if (scene.lights.size < std::max<VkDeviceSize>(1, scene.lightCount) * sizeof(GpuLight))
    return tooSmall("SceneView::lights", scene.lights.size,
                    std::max<VkDeviceSize>(1, scene.lightCount) * sizeof(GpuLight));
  return {};
}

}  // namespace

SceneBuffers readSceneBuffers(graph::Builder& b, const SceneView& scene, bool withLighting) {
  SceneBuffers buffers;
  if (scene.draws.empty()) return buffers;
  if (const std::string problem = sizeProblem(scene, withLighting); !problem.empty()) {
    b.fail(problem);
    return buffers;
  }
  // The textures' images: the passes bind the scene's own views, the graph orders them.
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const SceneImage& image = scene.images[i];
    graph::ImportedTexture imported;
    imported.image = image.image;
    imported.desc = image.desc;
    imported.usage = image.usage;
    imported.entry = image.state;
    imported.readOnly = true;
    b.read(b.importTexture("scene.image" + std::to_string(i), imported), graph::Access::SampledGraphics);
  }
  buffers.vertices = readImport(b, "scene.vertices", scene.vertices, scene, graph::Access::VertexBuffer);
  buffers.indices = readImport(b, "scene.indices", scene.indices, scene, graph::Access::IndexBuffer);
  buffers.materials =
      readImport(b, "scene.materials", scene.materials, scene, graph::Access::UniformGraphics);
  if (!withLighting) return buffers;
  buffers.drawTransforms = readImport(b, "scene.draw_transforms", scene.drawTransforms, scene,
                                      graph::Access::StorageBufferReadGraphics);
  buffers.lights =
      readImport(b, "scene.lights", scene.lights, scene, graph::Access::StorageBufferReadGraphics);
  return buffers;
}

}  // namespace prism::passes
