#include "viewer_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>

#include "prism/passes/material.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/try.hpp"
#include "scene_choice.hpp"

namespace {

using namespace prism;

constexpr glm::vec3 kOrbitCentre{0.0f, -1.5f, 0.0f};
constexpr float kOrbitRadius = 1.4f, kOrbiterRadius = 0.35f, kOrbitRadiansPerSecond = 0.8f;
constexpr float kRoomHalf = 3.0f;  // scene::defaultScene's room

// Four probes, one a quadrant of the room, each parallax-corrected against the room box.
void addLiveProbes(ibl::ProbeSet& set) {
  for (const float x : {-1.5f, 1.5f}) {
    for (const float z : {-1.5f, 1.5f}) {
      ibl::ProbeDesc probe;
      probe.position = {x, -1.5f, z};
      probe.influence.boxMin = {x < 0 ? -kRoomHalf : 0.0f, -kRoomHalf, z < 0 ? -kRoomHalf : 0.0f};
      probe.influence.boxMax = {x < 0 ? 0.0f : kRoomHalf, kRoomHalf, z < 0 ? 0.0f : kRoomHalf};
      probe.influence.blendDistance = 0.6f;
      probe.boxProjection = true;
      probe.projectionMin = glm::vec3(-kRoomHalf);
      probe.projectionMax = glm::vec3(kRoomHalf);
      probe.schedule.update = ibl::ProbeUpdate::EveryNFrames;
      (void)set.addProbe(probe);  // four fit the set's capacity
    }
  }
}

}  // namespace

scene::Scene defaultViewerScene(uint32_t& orbiterMaterial) {
  scene::Scene scene = scene::defaultScene();
  // The orbiter draws the room's chrome sphere primitive again, in a gold of its own that
  // glows a little, so the probes' re-captures show where it went.
  Material gold;
  gold.name = "orbiter_gold";
  gold.baseColor = {1.0f, 0.78f, 0.34f, 1.0f};
  gold.metallic = 1.0f;
  gold.roughness = 0.25f;
  gold.emissive = {0.6f, 0.3f, 0.05f};
  orbiterMaterial = uint32_t(scene.materials.size());
  scene.materials.push_back(gold);
  for (const scene::Mesh& mesh : std::vector<scene::Mesh>(scene.meshes)) {
    for (const scene::Primitive& primitive : mesh.primitives) {
      if (scene.materials[primitive.material].name != "chrome") continue;
      scene.meshes.push_back({"orbiter", {{primitive.firstIndex, primitive.indexCount, orbiterMaterial}}});
      scene.instances.push_back({uint32_t(scene.meshes.size() - 1), glm::mat4(1.0f)});
      break;
    }
    if (scene.meshes.back().name == "orbiter") break;
  }
  scene::Camera camera;
  camera.name = "viewer";
  camera.world = glm::inverse(glm::lookAtRH(glm::vec3(-2.8f, -0.3f, 2.8f), glm::vec3(0.4f, -2.2f, -0.4f),
                                            glm::vec3(0.0f, 1.0f, 0.0f)));
  camera.yfov = glm::radians(48.0f);
  camera.znear = 0.05f;
  camera.zfar = 30.0f;
  scene.cameras.push_back(camera);
  return scene;
}

Result<std::unique_ptr<ViewerScene>> ViewerScene::load(Context& context, const WindowDevice& device,
                                                       const std::string& name,
                                                       const std::optional<std::filesystem::path>& assetRoot,
                                                       const std::vector<Light>& extraLights,
                                                       uint32_t frameSlots) {
  std::unique_ptr<ViewerScene> loaded(new ViewerScene(device));
  loaded->name_ = name;
  uint32_t orbiterMaterial = ~0u;
  if (name == "default") {
    loaded->cpu_ = defaultViewerScene(orbiterMaterial);
  } else {
    PRISM_TRY_ASSIGN(loaded->cpu_, cli::loadScene(name, assetRoot));
  }
  for (const Light& light : extraLights) loaded->cpu_.lights.push_back(light);
  Result<scene::GpuScene> gpu = Error{"not recorded"};
  submitAndWait(device, [&](VkCommandBuffer commands) { gpu = scene::GpuScene::record(context, loaded->cpu_, commands); });
  if (!gpu) return Error{name + ": " + gpu.error().message};
  gpu->releaseStaging();
  loaded->gpu_ = std::move(*gpu);
  loaded->draws_ = loaded->gpu_->draws();
  for (const Material& material : loaded->cpu_.materials) {
    loaded->infos_.push_back(materialInfo(material));
    loaded->packed_.push_back(packMaterial(material));
  }
  for (size_t i = 0; i < loaded->draws_.size(); ++i) {
    if (loaded->draws_[i].material != orbiterMaterial) continue;
    loaded->animatedDraw_ = int(i);
    // The primitive's vertices sit around the chrome sphere's centre, 0.8 across in radius.
    const glm::vec3 centre = loaded->draws_[i].centre;
    loaded->animatedBase_ = glm::scale(glm::mat4(1.0f), glm::vec3(kOrbiterRadius / 0.8f)) *
                            glm::translate(glm::mat4(1.0f), -centre);
  }
  const SceneView base = loaded->gpu_->view();
  for (uint32_t slot = 0; slot < frameSlots; ++slot) {
    // Appended, not `"." + to_string(slot)`: GCC 12 at -O3 flags that with a false -Wrestrict.
    std::string suffix = ".";
    suffix += std::to_string(slot);
    loaded->transforms_.push_back(createMappedBuffer(
        device, std::max<VkDeviceSize>(1, loaded->draws_.size()) * sizeof(GpuDrawTransform),
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, ("viewer.draw_transforms" + suffix).c_str()));
    loaded->materials_.push_back(createMappedBuffer(
        device, std::max<VkDeviceSize>(1, loaded->cpu_.materials.size()) * base.materialStride,
        VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, ("viewer.materials" + suffix).c_str()));
  }
  if (loaded->animatedDraw_ >= 0) {
    ibl::ProbeSetDesc desc;
    desc.name = "viewer.probes";
    desc.capacity = 4;
    PRISM_TRY_ASSIGN(ibl::ProbeSet set, ibl::ProbeSet::create(context, desc));
    addLiveProbes(set);
    loaded->probes_ = std::move(set);
    loaded->animate(0.0);
  }
  return loaded;
}

ViewerScene::~ViewerScene() {
  for (MappedBuffer& buffer : transforms_) destroyBuffer(device_, buffer);
  for (MappedBuffer& buffer : materials_) destroyBuffer(device_, buffer);
}

void ViewerScene::animate(double seconds) {
  if (animatedDraw_ < 0) return;
  const float angle = float(seconds) * kOrbitRadiansPerSecond;
  const glm::vec3 at = kOrbitCentre + kOrbitRadius * glm::vec3(std::cos(angle), 0.0f, std::sin(angle));
  Draw& draw = draws_[size_t(animatedDraw_)];
  draw.world = glm::translate(glm::mat4(1.0f), at) * animatedBase_;
  draw.centre = at;
}

void ViewerScene::materialEdited(uint32_t material) {
  infos_[material] = materialInfo(cpu_.materials[material]);
  packed_[material] = packMaterial(cpu_.materials[material]);
}

SceneView ViewerScene::view(uint32_t slot) {
  SceneView view = gpu_->view();
  auto* transforms = static_cast<GpuDrawTransform*>(transforms_[slot].mapped);
  for (size_t i = 0; i < draws_.size(); ++i) transforms[i] = drawTransform(draws_[i].world);
  auto* materials = static_cast<std::byte*>(materials_[slot].mapped);
  for (size_t i = 0; i < packed_.size(); ++i)
    std::memcpy(materials + i * view.materialStride, &packed_[i], sizeof(GpuMaterial));
  view.drawTransforms = {transforms_[slot].buffer, transforms_[slot].size};
  view.materials = {materials_[slot].buffer, materials_[slot].size};
  view.draws = draws_;
  view.materialInfo = infos_;
  return view;
}
