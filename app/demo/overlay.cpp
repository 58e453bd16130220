#include "demo/overlay.h"

#include <stdexcept>
#include <string>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "demo/window.h"

namespace hart {
namespace {

void checkImGuiVulkan(VkResult result) {
    if (result < 0) throw std::runtime_error("the overlay's Vulkan backend failed: " + vk::to_string(static_cast<vk::Result>(result)));
}

} // namespace

Overlay::Overlay(const GpuContext& gpu, const Window& window, vk::RenderPass pass, std::uint32_t imageCount) {
    const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eCombinedImageSampler, .descriptorCount = 1};
    pool = vk::raii::DescriptorPool(gpu.device, vk::DescriptorPoolCreateInfo{
        .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, .maxSets = 1, .poolSizeCount = 1, .pPoolSizes = &size});

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = *gpu.instance;
    info.PhysicalDevice = *gpu.physicalDevice;
    info.Device = *gpu.device;
    info.QueueFamily = gpu.queueFamily;
    info.Queue = *gpu.queue;
    info.DescriptorPool = *pool;
    info.MinImageCount = 2;
    info.ImageCount = imageCount < 2 ? 2 : imageCount; // vertex buffers it rotates; one frame is in flight
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImGuiVulkan;
    ImGui_ImplVulkan_Init(&info, pass);
    gpu.submitAndWait("the overlay font upload", [](vk::CommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void Overlay::newFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void Overlay::record(vk::CommandBuffer cmd) {
    ImGui::Render();
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

void Overlay::skip() { ImGui::EndFrame(); }

} // namespace hart
