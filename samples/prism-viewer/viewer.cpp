#include "viewer.hpp"

#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera_control.hpp"
#include "frame_renderer.hpp"
#include "frame_stats.hpp"
#include "graph_panel.hpp"
#include "panels.hpp"
#include "prism/graph/graph_resources.hpp"
#include "prism/image/radiance_policy.hpp"
#include "prism/image/sun_extraction.hpp"
#include "prism/try.hpp"
#include "swapchain.hpp"
#include "ui_layer.hpp"
#include "viewer_scene.hpp"
#include "window_device.hpp"

namespace {

using namespace prism;
using Clock = std::chrono::steady_clock;

constexpr float kDeterministicStep = 1.0f / 60.0f;  // seconds a frame under --deterministic

// What GLFW's callbacks leave for the loop.
struct WindowInput {
  float wheel = 0.0f;
  std::vector<std::string> dropped;
  std::vector<int> keys;  // pressed this frame, not taken by the UI
};

struct FrameSlot {
  VkCommandBuffer commands = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;
  VkSemaphore acquired = VK_NULL_HANDLE;
  uint64_t frame = 0;  // the frame it last ran (0: none)
};

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options) : o_(options) {}
  int run();

 private:
  bool start();
  void stop();
  Status loadScene(const std::string& name);
  Status loadEnvironment(const std::optional<std::filesystem::path>& path);
  // Re-bakes the global probe from the loaded image, its rotation and its sun.
  Status applyEnvironment();
  void remakeSwapchain();
  void dropSwapchain();
  bool minimized(uint64_t tick) const;
  void handleInput(float seconds);
  void drawUi(const math::ViewCamera& camera);
  bool renderFrame(uint64_t tick, bool last);
  Status writeScreenshot();

  ViewerOptions o_;
  GLFWwindow* window_ = nullptr;
  WindowDevice device_;
  std::optional<Context> context_;
  std::optional<graph::GraphResources> resources_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<ViewerScene> scene_;
  Swapchain swapchain_;
  UiLayer ui_;
  std::vector<FrameSlot> slots_;
  WindowInput input_;
  CameraControl camera_;
  int sceneCamera_ = -1;
  ViewSettings settings_;
  EnvironmentState environment_;
  ProbeControls probeControls_;
  std::optional<SunLight> sun_;
  std::optional<ImageRgba32f> environmentImage_;  // as loaded (the sun still in it)
  std::string environmentName_;
  GraphSnapshot graph_;
  PassTimes times_;
  FrameStats stats_;
  bool showUi_ = true, graphPanel_ = true, vsync_ = true;
  Overlays overlays_;
  float tangentLength_ = 0.1f;  // the tangent frames' lines: 2.5% of the scene's framing distance
  int material_ = 0;
  uint64_t frame_ = 0, completed_ = 0;
  bool remake_ = false;
  double lastGpuMs_ = 0.0, lastUiMs_ = 0.0;  // the newest timed frame's
  MappedBuffer screenshot_;
  double lastX_ = 0.0, lastY_ = 0.0;
  bool dragging_ = false;
  std::string error_;
};

// GLFW's callbacks reach the loop's input through the window's user pointer (ImGui's
// backend, installed after them, chains to them).
WindowInput& inputOf(GLFWwindow* window) { return *static_cast<WindowInput*>(glfwGetWindowUserPointer(window)); }

bool Viewer::start() {
  showUi_ = o_.ui;
  vsync_ = o_.vsync;
  settings_ = o_.view;
  graphPanel_ = o_.graphPanel;
  overlays_ = o_.overlays;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(o_.width), int(o_.height), "prism-viewer", nullptr, nullptr);
  if (window_ == nullptr) {
    error_ = "glfwCreateWindow failed (is there a display? under CI: xvfb-run)";
    return false;
  }
  glfwSetWindowUserPointer(window_, &input_);
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { inputOf(w).wheel += float(dy); });
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) inputOf(w).dropped.emplace_back(paths[i]);
  });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_PRESS && !(ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard))
      inputOf(w).keys.push_back(key);
  });
  if (const std::string problem = device_.create(window_, o_.validation, o_.device); !problem.empty()) {
    error_ = problem;
    return false;
  }
  HostContextInfo info;
  info.instance = device_.instance;
  info.physicalDevice = device_.physicalDevice;
  info.device = device_.device;
  info.queueFamilyIndex = device_.queueFamily;
  info.getInstanceProcAddr = vkGetInstanceProcAddr;
  info.debugUtilsEnabled = true;
  info.enabledFeatureChain = &device_.enabledFeatures;  // what vkCreateDevice was given
  info.enabledExtensions = device_.enabledExtensions;
  Result<Context> context = Context::createFromHost(info);
  if (!context) {
    error_ = context.error().message;
    return false;
  }
  context_ = std::move(*context);
  resources_.emplace(*context_);
  resources_->enableTimestamps(true);
  Result<std::unique_ptr<FrameRenderer>> renderer = FrameRenderer::create(*context_, device_, o_.cubeSize);
  if (!renderer) {
    error_ = renderer.error().message;
    return false;
  }
  renderer_ = std::move(*renderer);
  for (uint32_t i = 0; i < o_.framesInFlight; ++i) {
    FrameSlot slot;
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = device_.commandPool;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    check(vkAllocateCommandBuffers(device_.device, &allocate, &slot.commands), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device_.device, &fence, nullptr, &slot.done), "vkCreateFence");
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    check(vkCreateSemaphore(device_.device, &semaphore, nullptr, &slot.acquired), "vkCreateSemaphore");
    const std::string name = "viewer.frame." + std::to_string(i);
    nameObject(device_, VK_OBJECT_TYPE_COMMAND_BUFFER, uint64_t(slot.commands), name.c_str());
    nameObject(device_, VK_OBJECT_TYPE_FENCE, uint64_t(slot.done), name.c_str());
    nameObject(device_, VK_OBJECT_TYPE_SEMAPHORE, uint64_t(slot.acquired), (name + ".acquired").c_str());
    slots_.push_back(slot);
  }
  environment_.rotationDegrees = o_.environmentRotation;
  environment_.sunExtracted = o_.extractSun;
  if (const Status loaded = loadEnvironment(o_.env); !loaded) {
    error_ = loaded.error().message;
    return false;
  }
  if (o_.extractSun && !environment_.sunExtracted) {
    error_ = "--extract-sun: " + environment_.sunProblem;
    return false;
  }
  if (const Status loaded = loadScene(o_.scene); !loaded) {
    error_ = loaded.error().message;
    return false;
  }
  if (!o_.camera.empty()) {
    const auto& cameras = scene_->cpu().cameras;
    sceneCamera_ = -1;
    std::string names;
    for (size_t i = 0; i < cameras.size(); ++i) {
      if (cameras[i].name == o_.camera) sceneCamera_ = int(i);
      names += (names.empty() ? "" : ", ") + cameras[i].name;
    }
    if (sceneCamera_ < 0) {
      error_ = "--camera " + o_.camera + ": the scene has no such camera (" +
               (names.empty() ? std::string("it has none") : "it has " + names) + ")";
      return false;
    }
    camera_.open(scene_->cpu(), sceneCamera_);
  }
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  swapchain_.create(device_, {uint32_t(width), uint32_t(height)}, vsync_, o_.framesInFlight);
  if (!swapchain_.valid()) {
    error_ = "the window has no size to make a swapchain for";
    return false;
  }
  ui_.create(device_, window_, swapchain_, o_.framesInFlight);
  return true;
}

Status Viewer::loadScene(const std::string& name) {
  if (device_.device != VK_NULL_HANDLE) vkDeviceWaitIdle(device_.device);
  std::vector<Light> extra;
  if (sun_) extra.push_back(lightFromSun(*sun_));
  Result<std::unique_ptr<ViewerScene>> loaded =
      ViewerScene::load(*context_, device_, name, o_.assetRoot, extra, o_.framesInFlight);
  if (!loaded) return loaded.error();
  scene_ = std::move(*loaded);
  if (o_.deterministic && scene_->probes()) {  // plans by item counts, not measured times
    for (uint32_t kind = 0; kind < ibl::kProbeWorkKinds; ++kind)
      scene_->probes()->scheduler().setCost(ibl::ProbeWork(kind), 1.0);
    probeControls_.budget = 2.0f;
  }
  tangentLength_ = 0.025f * cli::frameScene(scene_->cpu()).distance;
  sceneCamera_ = scene_->cpu().cameras.empty() ? -1 : 0;
  camera_.open(scene_->cpu(), sceneCamera_);
  material_ = 0;
  return {};
}

Status Viewer::loadEnvironment(const std::optional<std::filesystem::path>& path) {
  // A file that fails to load leaves the environment as it was.
  std::optional<ImageRgba32f> loaded;
  if (path) {
    Result<ImageRgba32f> image = loadImage(*path);
    if (!image) return image.error();
    Result<PixelRepairs> repairs = applyRadiancePolicy(*image, path->string(), NonFinitePixels::Zero);
    if (!repairs) return repairs.error();
    if (const std::string problem =
            passes::layoutProblem(passes::EnvironmentLayout::Equirect, image->width, image->height);
        !problem.empty())
      return Error{path->string() + ": " + problem};
    loaded = std::move(*image);
  }
  environmentImage_ = std::move(loaded);
  environmentName_ = path ? path->string() : std::string();
  return applyEnvironment();
}

Status Viewer::applyEnvironment() {
  if (device_.device != VK_NULL_HANDLE) vkDeviceWaitIdle(device_.device);
  std::optional<SunLight> sun;
  std::optional<ImageRgba32f> source = environmentImage_;
  environment_.sunProblem.clear();
  if (source && environment_.sunExtracted) {
    Result<SunLight> found = extractSun(*source, environmentName_);
    if (found) {
      sun = *found;
    } else {
      environment_.sunProblem = found.error().message;
      environment_.sunExtracted = false;
    }
  }
  const bool lightsChanged = sun.has_value() != sun_.has_value();
  sun_ = sun;
  renderer_->setSkyboxSun(sun_);
  if (lightsChanged && scene_) {  // the sun is one of the scene's lights; the camera stays
    const CameraControl camera = camera_;
    PRISM_TRY(loadScene(scene_->name()));
    camera_ = camera;
  }
  return renderer_->setEnvironment(std::move(source), environment_.rotationDegrees);
}

void Viewer::dropSwapchain() {
  if (!swapchain_.valid()) return;
  vkDeviceWaitIdle(device_.device);
  for (VkImage image : swapchain_.images) resources_->forgetImage(image);
  swapchain_.destroy(device_);
  ui_.swapchainChanged(swapchain_);
}

void Viewer::remakeSwapchain() {
  vkDeviceWaitIdle(device_.device);
  for (VkImage image : swapchain_.images) resources_->forgetImage(image);
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  swapchain_.create(device_, {uint32_t(width), uint32_t(height)}, vsync_, o_.framesInFlight);
  ui_.swapchainChanged(swapchain_);
  remake_ = false;
}

bool Viewer::minimized(uint64_t tick) const {
  if (o_.minimizeAt && tick >= *o_.minimizeAt && tick < *o_.minimizeAt + o_.minimizedFrames) return true;
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) || width == 0 || height == 0;
}

void Viewer::handleInput(float seconds) {
  const ImGuiIO& io = ImGui::GetIO();
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  const float dx = float(x - lastX_), dy = float(y - lastY_);
  lastX_ = x, lastY_ = y;
  const bool left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool middle = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  if (!left && !middle && !right) dragging_ = false;
  else if (!dragging_ && !io.WantCaptureMouse) dragging_ = true;  // a drag that started over the picture
  if (dragging_ && (dx != 0.0f || dy != 0.0f)) {
    const bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
    if (middle || (left && shift)) camera_.pan(dx, dy);
    else if (left) camera_.orbit(dx, dy);
    else if (right) camera_.look(dx, dy);
  }
  if (input_.wheel != 0.0f && !io.WantCaptureMouse) camera_.zoom(input_.wheel);
  input_.wheel = 0.0f;
  if (right && !io.WantCaptureKeyboard) {
    const auto held = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS ? 1.0f : 0.0f; };
    const float step = 0.5f * seconds;  // half the scene's framing distance a second
    const float forward = held(GLFW_KEY_W) - held(GLFW_KEY_S), sideways = held(GLFW_KEY_D) - held(GLFW_KEY_A);
    const float up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
    if (forward != 0.0f || sideways != 0.0f || up != 0.0f) camera_.fly(forward * step, sideways * step, up * step);
  }
  for (const int key : input_.keys) {
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    if (key == GLFW_KEY_F) camera_.frameScene();
    if (key == GLFW_KEY_H) showUi_ = !showUi_;
    if (key == GLFW_KEY_C && !scene_->cpu().cameras.empty()) {
      sceneCamera_ = (sceneCamera_ + 1) % int(scene_->cpu().cameras.size());
      camera_.open(scene_->cpu(), sceneCamera_);
    }
  }
  input_.keys.clear();
  for (const std::string& path : input_.dropped) {
    const std::string extension = std::filesystem::path(path).extension().string();
    Status loaded;
    if (extension == ".gltf" || extension == ".glb") loaded = loadScene(path);
    else if (extension == ".hdr" || extension == ".exr") loaded = loadEnvironment(path);
    else loaded = Error{path + ": drop a .gltf, .glb, .hdr or .exr"};
    if (!loaded) std::fprintf(stderr, "prism-viewer: %s\n", loaded.error().message.c_str());
  }
  input_.dropped.clear();
}

void Viewer::drawUi(const math::ViewCamera& camera) {
  ui_.beginFrame(o_.deterministic ? kDeterministicStep : 0.0f);
  if (showUi_) {
    if (graphPanel_) drawGraphPanel(graph_, times_, o_.deterministic, &graphPanel_);
    drawMaterialPanel(*scene_, material_);
    const EnvironmentRequest request = drawEnvironmentPanel(settings_, environment_, *renderer_);
    drawDebugPanel(settings_, graph::TextureDesc::fullMipCount(renderer_->cubeSize()), overlays_);
    drawProbePanel(scene_->probes(), probeControls_, settings_.localProbes, o_.deterministic);
    const ViewRequest view = drawViewPanel(scene_->cpu().cameras, sceneCamera_, vsync_);
    if (view.openCamera) camera_.open(scene_->cpu(), sceneCamera_);
    if (view.frameScene) camera_.frameScene();
    if (view.vsyncChanged) remake_ = true;
    if (overlays_.influenceBoxes && scene_->probes())
      drawInfluenceBoxes(*scene_->probes(), camera, swapchain_.extent);
    if (overlays_.tangentFrames) {
      drawTangentFrames(scene_->cpu(), scene_->draws(), camera, swapchain_.extent, tangentLength_, 1500);
    }
    if (request.rebake) {
      if (const Status baked = applyEnvironment(); !baked)
        std::fprintf(stderr, "prism-viewer: %s\n", baked.error().message.c_str());
    }
  }
  ui_.endFrame();
}

bool Viewer::renderFrame(uint64_t tick, bool last) {
  const uint32_t slotIndex = uint32_t(tick % slots_.size());
  FrameSlot& slot = slots_[slotIndex];
  if (slot.frame != 0) {  // the slot's previous frame must be done before it is reused
    check(vkWaitForFences(device_.device, 1, &slot.done, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    completed_ = std::max(completed_, slot.frame);
    slot.frame = 0;
  }
  uint32_t image = 0;
  const VkResult acquired =
      vkAcquireNextImageKHR(device_.device, swapchain_.handle, UINT64_MAX, slot.acquired, VK_NULL_HANDLE, &image);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    remake_ = true;
    return false;
  }
  if (acquired == VK_SUBOPTIMAL_KHR) remake_ = true;  // this frame still presents
  else check(acquired, "vkAcquireNextImageKHR");
  check(vkResetFences(device_.device, 1, &slot.done), "vkResetFences");

  ++frame_;
  if (const Status begun = resources_->beginFrame(frame_, completed_); !begun) {
    error_ = begun.error().message;
    return false;
  }
  if (Result<std::vector<graph::PassTiming>> timings = resources_->passTimings(); timings) {
    times_.add(*timings);
    if (!timings->empty()) {
      lastGpuMs_ = lastUiMs_ = 0.0;
      for (const graph::PassTiming& timing : *timings) {
        lastGpuMs_ += timing.milliseconds;
        if (timing.pass == "viewer.ui") lastUiMs_ += timing.milliseconds;
      }
    }
    if (scene_->probes() && !o_.deterministic) scene_->probes()->measured(*timings);
  }
  const float seconds = o_.deterministic ? float(tick) * kDeterministicStep : float(glfwGetTime());
  scene_->animate(seconds);
  const math::ViewCamera camera =
      camera_.camera(float(swapchain_.extent.width) / float(swapchain_.extent.height));
  drawUi(camera);

  graph::FrameGraph graph;
  const SceneView view = scene_->view(slotIndex);
  passes::LocalProbes local;
  if (ibl::ProbeSet* probes = scene_->probes())
    local = probes->add(graph, frame_, view, probeControls_.frozen ? 0.0 : double(probeControls_.budget));
  const FrameTarget target{swapchain_.images[image], swapchain_.format, swapchain_.usage, swapchain_.extent};
  graph::Texture swapchain = renderer_->add(graph, view, local, camera, scene_->cpu().probe, settings_, target);
  if (showUi_) swapchain = ui_.add(graph, swapchain, image);
  if (last && o_.screenshot) {
    const VkDeviceSize bytes = VkDeviceSize(swapchain_.extent.width) * swapchain_.extent.height * 4;
    if (screenshot_.size != bytes) {
      destroyBuffer(device_, screenshot_);
      screenshot_ = createMappedBuffer(device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "viewer.screenshot");
    }
    struct Copy {
      graph::Texture image;
      VkBuffer buffer;
    };
    graph.addPass<Copy>(
        "viewer.screenshot",
        [&](graph::Builder& b, Copy& d) {
          d.image = b.read(swapchain, Access::TransferSrc);
          d.buffer = screenshot_.buffer;
          b.sideEffect();
        },
        [](const Copy& d, graph::PassContext& pass) {
          const graph::TextureDesc& desc = pass.desc(d.image);
          VkBufferImageCopy region{};
          region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
          region.imageExtent = {desc.width, desc.height, 1};
          vkCmdCopyImageToBuffer(pass.commands(), pass.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, d.buffer,
                                 1, &region);
        });
  }
  if (const Status compiled = graph.compile(*resources_); !compiled) {
    error_ = compiled.error().message;
    return false;
  }
  graph_ = GraphSnapshot::of(graph);

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(slot.commands, &begin), "vkBeginCommandBuffer");
  if (const Status executed = graph.execute(*resources_, slot.commands); !executed) {
    error_ = executed.error().message;
    return false;
  }
  check(vkEndCommandBuffer(slot.commands), "vkEndCommandBuffer");
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &slot.acquired;
  submit.pWaitDstStageMask = &waitStage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &slot.commands;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &swapchain_.renderDone[image];
  check(vkQueueSubmit(device_.queue, 1, &submit, slot.done), "vkQueueSubmit");
  slot.frame = frame_;
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &swapchain_.renderDone[image];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_.handle;
  present.pImageIndices = &image;
  const VkResult presented = vkQueuePresentKHR(device_.queue, &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) remake_ = true;
  else check(presented, "vkQueuePresentKHR");
  return true;
}

Status Viewer::writeScreenshot() {
  vkDeviceWaitIdle(device_.device);
  const VkExtent2D extent = swapchain_.extent;
  ImageRgba32f picture = ImageRgba32f::filled(extent.width, extent.height, 0, 0, 0, 1);
  const auto* bytes = static_cast<const uint8_t*>(screenshot_.mapped);
  const bool bgra = swapchain_.format == VK_FORMAT_B8G8R8A8_SRGB || swapchain_.format == VK_FORMAT_B8G8R8A8_UNORM;
  for (size_t texel = 0; texel < size_t(extent.width) * extent.height; ++texel) {
    for (size_t c = 0; c < 4; ++c) {
      const size_t from = bgra && c < 3 ? 2 - c : c;
      const float encoded = float(bytes[texel * 4 + from]) / 255.0f;
      picture.pixels[texel * 4 + c] = c == 3 ? encoded : srgbToLinear(encoded);
    }
  }
  return writePng(*o_.screenshot, picture);
}

int Viewer::run() {
  if (!glfwInit()) {
    std::fprintf(stderr, "prism-viewer: glfwInit failed (no display? under CI: xvfb-run)\n");
    return 1;
  }
  bool ok = start();
  uint64_t rendered = 0;
  Clock::time_point previous = Clock::now();
  for (uint64_t tick = 1; ok && !glfwWindowShouldClose(window_) && (o_.frames == 0 || tick <= o_.frames); ++tick) {
    glfwPollEvents();
    if (o_.resizeAt && tick == *o_.resizeAt) glfwSetWindowSize(window_, int(o_.resizeWidth), int(o_.resizeHeight));
    if (minimized(tick)) {
      dropSwapchain();  // no swapchain while there is nothing to show, and no busy loop
      glfwWaitEventsTimeout(o_.minimizeAt ? 0.01 : 0.1);
      continue;
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    if (remake_ || !swapchain_.valid() || uint32_t(width) != swapchain_.extent.width ||
        uint32_t(height) != swapchain_.extent.height)
      remakeSwapchain();
    if (!swapchain_.valid()) continue;
    const Clock::time_point now = Clock::now();
    const float seconds = std::chrono::duration<float>(now - previous).count();
    previous = now;
    handleInput(o_.deterministic ? kDeterministicStep : seconds);
    if (o_.orbitDegreesPerFrame != 0.0f) camera_.orbit(o_.orbitDegreesPerFrame / 0.2865f, 0.0f);
    if (!o_.cameraPath.empty()) camera_.followPath(o_.cameraPath, tick);
    const bool last = o_.frames != 0 && tick == o_.frames;
    if (!renderFrame(tick, last)) {
      ok = error_.empty();
      continue;
    }
    ++rendered;
    if (o_.printStats && o_.ui) showUi_ = stats_.record(tick, showUi_, seconds * 1000.0, lastGpuMs_, lastUiMs_);
  }
  if (ok && o_.screenshot && device_.validationMessages > 0) {
    error_ = "validation reported problems; no screenshot written";
    ok = false;
  } else if (ok && o_.screenshot) {
    if (const Status written = writeScreenshot(); !written) {
      error_ = written.error().message;
      ok = false;
    }
  }
  if (o_.printStats) {
    stats_.print(swapchain_.extent);
    for (const GraphSnapshot::Pass& pass : graph_.passes)
      std::fprintf(stderr, "prism-viewer: stats: %-44s %8.3f ms GPU (smoothed)\n", pass.name.c_str(),
                   std::max(0.0, times_.milliseconds(pass.name)));
  }
  stop();
  if (!error_.empty()) std::fprintf(stderr, "prism-viewer: %s\n", error_.c_str());
  const uint32_t messages = device_.validationMessages;
  if (messages > 0) std::fprintf(stderr, "prism-viewer: %u validation messages\n", messages);
  std::fprintf(stderr, "prism-viewer: %llu frames rendered\n", (unsigned long long)rendered);
  return ok && messages == 0 ? 0 : 1;
}

void Viewer::stop() {
  if (device_.device != VK_NULL_HANDLE) vkDeviceWaitIdle(device_.device);
  ui_.destroy();
  destroyBuffer(device_, screenshot_);
  for (FrameSlot& slot : slots_) {
    vkDestroyFence(device_.device, slot.done, nullptr);
    vkDestroySemaphore(device_.device, slot.acquired, nullptr);
  }
  slots_.clear();
  if (swapchain_.valid()) {
    for (VkImage image : swapchain_.images) resources_->forgetImage(image);
    swapchain_.destroy(device_);
  }
  scene_.reset();
  renderer_.reset();
  resources_.reset();
  context_.reset();
  device_.destroy();
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace

int runViewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}
