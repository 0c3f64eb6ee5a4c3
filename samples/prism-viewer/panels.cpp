#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace {

using namespace prism;

// The classic IOR table.
struct IorPreset {
  const char* name;
  float ior;
};
constexpr std::array<IorPreset, 8> kIorPresets{{{"air", 1.0003f},
                                                {"water", 1.33f},
                                                {"crown glass", 1.5f},
                                                {"flint glass", 1.62f},
                                                {"dense flint", 1.9f},
                                                {"sapphire", 1.77f},
                                                {"diamond", 2.42f},
                                                {"custom", 0.0f}}};

// The panels stack, collapsed, down the right edge.
void placeRightPanel(float y, float height) {
  const float width = std::min(320.0f, 0.4f * ImGui::GetIO().DisplaySize.x);
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - width - 10.0f, y), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
}

const char* const kDisplacements[] = {"none", "tessellation", "vertex"};
const char* const kParallax[] = {"none", "offset", "occlusion", "relief"};

}  // namespace

void drawMaterialPanel(ViewerScene& scene, int& selected) {
  std::vector<Material>& materials = scene.cpu().materials;
  if (materials.empty()) return;
  placeRightPanel(10, 270);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Material")) {
    ImGui::End();
    return;
  }
  selected = std::clamp(selected, 0, int(materials.size()) - 1);
  if (ImGui::BeginCombo("material", materials[size_t(selected)].name.c_str())) {
    for (int i = 0; i < int(materials.size()); ++i) {
      if (ImGui::Selectable(materials[size_t(i)].name.c_str(), i == selected)) selected = i;
    }
    ImGui::EndCombo();
  }
  Material& m = materials[size_t(selected)];
  bool edited = ImGui::ColorEdit3("base colour", &m.baseColor.x);
  edited |= ImGui::SliderFloat("metallic", &m.metallic, 0.0f, 1.0f);
  edited |= ImGui::SliderFloat("roughness", &m.roughness, 0.0f, 1.0f);
  edited |= ImGui::SliderFloat("transmission", &m.transmission, 0.0f, 1.0f);
  edited |= ImGui::SliderFloat("IOR", &m.ior, 1.0f, 3.0f, "%.4f");
  const char* preset = "custom";
  for (const IorPreset& p : kIorPresets) {
    if (p.ior == m.ior) preset = p.name;
  }
  if (ImGui::BeginCombo("IOR preset", preset)) {
    for (const IorPreset& p : kIorPresets) {
      if (p.ior > 0.0f && ImGui::Selectable(p.name, p.ior == m.ior)) {
        m.ior = p.ior;
        edited = true;
      }
    }
    ImGui::EndCombo();
  }
  edited |= ImGui::SliderFloat("thickness", &m.thickness, 0.0f, 2.0f);
  edited |= ImGui::SliderFloat("dispersion", &m.dispersion, 0.0f, 10.0f);
  int displacement = int(m.displacement);
  if (ImGui::Combo("displacement", &displacement, kDisplacements, 3)) {
    m.displacement = Displacement(displacement);
    edited = true;
  }
  int parallax = int(m.parallax);
  if (ImGui::Combo("parallax", &parallax, kParallax, 4)) {
    m.parallax = Parallax(parallax);
    edited = true;
  }
  edited |= ImGui::SliderFloat("displacement scale", &m.displacementScale, 0.0f, 0.3f);
  if (m.heightTexture.texture < 0) ImGui::TextDisabled("(no height map: displacement and parallax show nothing)");
  if (edited) scene.materialEdited(uint32_t(selected));
  ImGui::End();
}

EnvironmentRequest drawEnvironmentPanel(ViewSettings& settings, EnvironmentState& environment,
                                        const FrameRenderer& renderer) {
  EnvironmentRequest request;
  placeRightPanel(34, 230);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Environment")) {
    ImGui::End();
    return request;
  }
  ImGui::SliderFloat("exposure (EV)", &settings.tonemap.exposure, -8.0f, 8.0f);
  const char* const mappings[] = {"none", "aces", "reinhard", "neutral"};
  int mapping = int(settings.tonemap.mapping);
  if (ImGui::Combo("tonemap", &mapping, mappings, 4)) settings.tonemap.mapping = math::Tonemap(mapping);
  ImGui::SliderFloat("skybox level", &settings.skyboxLevel, 0.0f, float(prism::graph::TextureDesc::fullMipCount(renderer.cubeSize()) - 1));
  int diffuse = int(settings.diffuse);
  const char* const sources[] = {"SH9", "irradiance cube"};
  if (ImGui::Combo("diffuse", &diffuse, sources, 2)) settings.diffuse = passes::DiffuseSource(diffuse);
  ImGui::Checkbox("multi-scatter GGX", &settings.multiScatter);
  if (renderer.hasImageEnvironment()) {
    ImGui::SliderFloat("rotation", &environment.rotationDegrees, -180.0f, 180.0f, "%.0f deg");
    request.rebake = ImGui::IsItemDeactivatedAfterEdit();  // re-bakes once, on release
    if (ImGui::Checkbox("extract the sun", &environment.sunExtracted)) request.rebake = true;
    if (!environment.sunProblem.empty()) ImGui::TextWrapped("%s", environment.sunProblem.c_str());
  } else {
    ImGui::TextDisabled("the room, captured: rotation and sun need --env");
  }
  if (renderer.bakes()) ImGui::TextUnformatted("baking the probe...");
  ImGui::End();
  return request;
}

void drawDebugPanel(ViewSettings& settings, uint32_t specularLevels, Overlays& overlays) {
  placeRightPanel(58, 170);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Debug views")) {
    ImGui::End();
    return;
  }
  const char* const modes[] = {"shaded", "specular chain cross", "irradiance cube cross"};
  int mode = int(settings.mode);
  if (ImGui::Combo("view", &mode, modes, 3)) settings.mode = ViewMode(mode);
  if (settings.mode == ViewMode::SpecularCross) {
    int level = int(settings.crossLevel);
    if (ImGui::SliderInt("level", &level, 0, int(specularLevels) - 1)) settings.crossLevel = uint32_t(level);
  }
  const char* const views[] = {"none", "normals", "tangents", "uvs", "mip level read", "diffuse light (SH9 / cube)"};
  int view = int(settings.debugView);
  if (ImGui::Combo("shading", &view, views, 6)) settings.debugView = passes::ForwardDebugView(view);
  ImGui::Checkbox("tangent frames", &overlays.tangentFrames);
  ImGui::Checkbox("probe influence boxes", &overlays.influenceBoxes);
  ImGui::End();
}

void drawProbePanel(ibl::ProbeSet* probes, ProbeControls& controls, bool& blended, bool deterministic) {
  if (probes == nullptr) return;
  placeRightPanel(82, 200);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Live probes")) {
    ImGui::End();
    return;
  }
  ImGui::Checkbox("blended into shading", &blended);
  ImGui::Checkbox("frozen", &controls.frozen);
  ImGui::SliderFloat(deterministic ? "budget (items)" : "budget (ms)", &controls.budget, 0.0f, 16.0f);
  const char* const states[] = {"stale", "live", "waiting", "updating"};
  if (ImGui::BeginTable("probes", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("probe");
    ImGui::TableSetupColumn("state");
    ImGui::TableSetupColumn("generation");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (uint32_t p = 0; p < probes->probeCount(); ++p) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%u", p);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(states[size_t(probes->state(p))]);
      ImGui::TableNextColumn();
      ImGui::Text("%llu", (unsigned long long)probes->generation(p));
      ImGui::TableNextColumn();
      ImGui::PushID(int(p));
      if (ImGui::SmallButton("update now")) probes->updateNow(p);
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

ViewRequest drawViewPanel(const std::vector<scene::Camera>& cameras, int& camera, bool& vsync) {
  ViewRequest request;
  placeRightPanel(106, 120);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("View")) {
    ImGui::End();
    return request;
  }
  const char* current = camera >= 0 && camera < int(cameras.size()) ? cameras[size_t(camera)].name.c_str() : "free";
  if (ImGui::BeginCombo("camera", current)) {
    for (int i = 0; i < int(cameras.size()); ++i) {
      if (ImGui::Selectable(cameras[size_t(i)].name.c_str(), i == camera)) {
        camera = i;
        request.openCamera = true;
      }
    }
    ImGui::EndCombo();
  }
  request.frameScene = ImGui::Button("frame the scene (F)");
  request.vsyncChanged = ImGui::Checkbox("vsync", &vsync);
  ImGui::TextDisabled("H hides the UI");
  ImGui::End();
  return request;
}

namespace {

// Where a clip-space point lands in the window (false behind the eye).
bool onScreen(const glm::vec4& clip, VkExtent2D extent, ImVec2& at) {
  if (clip.w <= 0.0f) return false;
  at = ImVec2((clip.x / clip.w * 0.5f + 0.5f) * float(extent.width), (clip.y / clip.w * 0.5f + 0.5f) * float(extent.height));
  return true;
}

}  // namespace

void drawTangentFrames(const scene::Scene& scene, std::span<const Draw> draws, const math::ViewCamera& camera,
                       VkExtent2D extent, float length, uint32_t most) {
  uint64_t indices = 0;
  for (const Draw& draw : draws) indices += draw.indexCount;
  if (indices == 0) return;
  const uint64_t stride = std::max<uint64_t>(1, indices / most);
  ImDrawList* lines = ImGui::GetBackgroundDrawList();
  const glm::mat4 clip = camera.viewProjection();
  for (const Draw& draw : draws) {
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(draw.world)));
    for (uint64_t i = 0; i < draw.indexCount; i += stride) {
      const Vertex& v = scene.vertices[scene.indices[draw.firstIndex + i]];
      const glm::vec3 p(draw.world * glm::vec4(v.position, 1.0f));
      const glm::vec3 n = glm::normalize(normalMatrix * v.normal);
      const glm::vec3 t = glm::normalize(glm::mat3(draw.world) * glm::vec3(v.tangent));
      const glm::vec3 b = v.tangent.w * glm::cross(n, t);
      if (glm::dot(n, camera.eye - p) <= 0.0f) continue;  // the far side: no depth test to hide it
      ImVec2 from, to;
      if (!onScreen(clip * glm::vec4(p, 1.0f), extent, from)) continue;
      const std::pair<glm::vec3, ImU32> axes[] = {{t, IM_COL32(240, 60, 60, 255)},
                                                  {b, IM_COL32(60, 220, 60, 255)},
                                                  {n, IM_COL32(70, 110, 255, 255)}};
      for (const auto& [axis, color] : axes) {
        if (onScreen(clip * glm::vec4(p + axis * length, 1.0f), extent, to)) lines->AddLine(from, to, color);
      }
    }
  }
}

void drawInfluenceBoxes(const ibl::ProbeSet& probes, const math::ViewCamera& camera, VkExtent2D extent) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const glm::mat4 clip = camera.viewProjection();
  for (uint32_t p = 0; p < probes.probeCount(); ++p) {
    const math::ProbeInfluence& box = probes.probe(p).influence;
    glm::vec4 corners[8];
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? box.boxMax.x : box.boxMin.x, (c & 2) ? box.boxMax.y : box.boxMin.y,
                             (c & 4) ? box.boxMax.z : box.boxMin.z);
      corners[c] = clip * glm::vec4(corner, 1.0f);
    }
    const ImU32 color = IM_COL32(255, 220, 60, 200);
    for (int a = 0; a < 8; ++a) {
      for (const int bit : {1, 2, 4}) {
        const int b = a | bit;
        ImVec2 from, to;  // an edge with a corner behind the eye is skipped
        if (b != a && onScreen(corners[a], extent, from) && onScreen(corners[b], extent, to))
          draw->AddLine(from, to, color, 1.5f);
      }
    }
  }
}
