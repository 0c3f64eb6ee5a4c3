// The scene the viewer shows, as a host keeps one: the CPU scene (the material panel edits
// its materials), the GPU scene Prism uploaded, and per frame slot the viewer's own
// draw-transform and material buffers, rewritten each frame (animation, edits) and handed
// to the passes in a SceneView. The default scene is the built-in room with a sphere
// orbiting in it, and four live probes (ibl::ProbeSet) that re-capture it as it moves.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prism/context.hpp"
#include "prism/ibl/probe_set.hpp"
#include "prism/scene/gpu_scene.hpp"
#include "prism/scene/scene.hpp"
#include "window_device.hpp"

class ViewerScene {
 public:
  // `name`: --scene's value. `extraLights`: a sun taken out of the environment, say.
  static prism::Result<std::unique_ptr<ViewerScene>> load(prism::Context& context, const WindowDevice& device,
                                                          const std::string& name,
                                                          const std::optional<std::filesystem::path>& assetRoot,
                                                          const std::vector<prism::Light>& extraLights,
                                                          uint32_t frameSlots);
  ~ViewerScene();

  const std::string& name() const { return name_; }
  prism::scene::Scene& cpu() { return cpu_; }
  // Moves the animated object to where it is at `seconds`.
  void animate(double seconds);
  // The material panel changed material `material`.
  void materialEdited(uint32_t material);
  // Writes slot `slot`'s buffers and returns the view the frame's passes draw.
  prism::SceneView view(uint32_t slot);
  // The live probes (the default scene's), or none.
  prism::ibl::ProbeSet* probes() { return probes_ ? &*probes_ : nullptr; }
  // The draws as this frame places them (the animated one moved).
  const std::vector<prism::Draw>& draws() const { return draws_; }

 private:
  ViewerScene(const WindowDevice& device) : device_(device) {}
  const WindowDevice& device_;
  std::string name_;
  prism::scene::Scene cpu_;
  std::optional<prism::scene::GpuScene> gpu_;
  std::vector<prism::Draw> draws_;
  std::vector<prism::MaterialInfo> infos_;
  std::vector<prism::GpuMaterial> packed_;  // what the material buffers hold, repacked on edits
  std::vector<MappedBuffer> transforms_, materials_;  // per frame slot
  int animatedDraw_ = -1;
  glm::mat4 animatedBase_{1.0f};  // the orbiting primitive: its mesh to unit size at the origin
  std::optional<prism::ibl::ProbeSet> probes_;
};

// The default scene: the room, an orbiting sphere, a camera inside; `orbiterMaterial`
// gets the orbiting sphere's material (its draw is the one with it).
prism::scene::Scene defaultViewerScene(uint32_t& orbiterMaterial);
