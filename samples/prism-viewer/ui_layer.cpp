#include "ui_layer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <string>

namespace {
void checkImgui(VkResult result) { check(result, "Dear ImGui's Vulkan backend"); }
}  // namespace

void UiLayer::create(const WindowDevice& device, GLFWwindow* window, const Swapchain& swapchain,
                     uint32_t framesInFlight) {
  device_ = &device;
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the same layout every run (screenshots are compared)
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window, true);

  VkAttachmentDescription color{};
  color.format = swapchain.format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // over the frame
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;  // the graph's barriers
  const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  check(vkCreateRenderPass(device.device, &info, nullptr, &renderPass_), "vkCreateRenderPass");
  nameObject(device, VK_OBJECT_TYPE_RENDER_PASS, uint64_t(renderPass_), "viewer.ui");

  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = 8;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  check(vkCreateDescriptorPool(device.device, &pool, nullptr, &descriptors_), "vkCreateDescriptorPool");
  nameObject(device, VK_OBJECT_TYPE_DESCRIPTOR_POOL, uint64_t(descriptors_), "viewer.ui");

  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = device.instance;
  init.PhysicalDevice = device.physicalDevice;
  init.Device = device.device;
  init.QueueFamily = device.queueFamily;
  init.Queue = device.queue;
  init.DescriptorPool = descriptors_;
  init.MinImageCount = std::max(2u, swapchain.minImages);
  // The backend cycles its vertex buffers over ImageCount frames: more than in flight.
  init.ImageCount = std::max<uint32_t>(uint32_t(swapchain.images.size()), framesInFlight + 1);
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = checkImgui;
  ImGui_ImplVulkan_Init(&init, renderPass_);
  submitAndWait(device, [](VkCommandBuffer commands) { ImGui_ImplVulkan_CreateFontsTexture(commands); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  createFramebuffers(swapchain);
  created_ = true;
}

void UiLayer::destroy() {
  if (!created_) return;
  vkDeviceWaitIdle(device_->device);
  destroyFramebuffers();
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroyDescriptorPool(device_->device, descriptors_, nullptr);
  vkDestroyRenderPass(device_->device, renderPass_, nullptr);
  created_ = false;
}

void UiLayer::createFramebuffers(const Swapchain& swapchain) {
  extent_ = swapchain.extent;
  for (size_t i = 0; i < swapchain.views.size(); ++i) {
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = renderPass_;
    info.attachmentCount = 1;
    info.pAttachments = &swapchain.views[i];
    info.width = swapchain.extent.width;
    info.height = swapchain.extent.height;
    info.layers = 1;
    framebuffers_.push_back(VK_NULL_HANDLE);
    check(vkCreateFramebuffer(device_->device, &info, nullptr, &framebuffers_.back()), "vkCreateFramebuffer");
    const std::string name = "viewer.ui." + std::to_string(i);
    nameObject(*device_, VK_OBJECT_TYPE_FRAMEBUFFER, uint64_t(framebuffers_.back()), name.c_str());
  }
}

void UiLayer::destroyFramebuffers() {
  for (VkFramebuffer framebuffer : framebuffers_) vkDestroyFramebuffer(device_->device, framebuffer, nullptr);
  framebuffers_.clear();
}

void UiLayer::swapchainChanged(const Swapchain& swapchain) {
  destroyFramebuffers();
  if (swapchain.valid()) createFramebuffers(swapchain);
}

void UiLayer::beginFrame(float deltaSeconds) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (deltaSeconds > 0.0f) ImGui::GetIO().DeltaTime = deltaSeconds;
  ImGui::NewFrame();
}

void UiLayer::endFrame() { ImGui::Render(); }

prism::graph::Texture UiLayer::add(prism::graph::FrameGraph& graph, prism::graph::Texture swapchain,
                                   uint32_t image) const {
  struct Ui {
    prism::graph::Texture target;
    VkRenderPass renderPass;
    VkFramebuffer framebuffer;
    VkExtent2D extent;
  };
  return graph
      .addPass<Ui>(
          "viewer.ui",
          [&](prism::graph::Builder& b, Ui& d) {
            d.target = b.write(swapchain, prism::Access::ColorAttachmentWrite);
            d.renderPass = renderPass_;
            d.framebuffer = framebuffers_.at(image);
            d.extent = extent_;
          },
          [](const Ui& d, prism::graph::PassContext& pass) {
            VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
            begin.renderPass = d.renderPass;
            begin.framebuffer = d.framebuffer;
            begin.renderArea.extent = d.extent;
            vkCmdBeginRenderPass(pass.commands(), &begin, VK_SUBPASS_CONTENTS_INLINE);
            ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), pass.commands());
            vkCmdEndRenderPass(pass.commands());
          })
      .target;
}
