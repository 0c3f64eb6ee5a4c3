#include "passes/scene_imports.hpp"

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

}  // namespace

SceneBuffers readSceneBuffers(graph::Builder& b, const SceneView& scene, bool withLighting) {
  SceneBuffers buffers;
  if (scene.draws.empty()) return buffers;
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
