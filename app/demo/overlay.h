// Dear ImGui over the window: its context, the GLFW and Vulkan backends, the font upload. The
// panel's contents are overlay_panel's; this only runs ImGui's frame.
#pragma once

#include <cstdint>

#include "gpu/gpu_context.h"

namespace hart {

class Window;

class Overlay {
public:
    // pass: the render pass the overlay is drawn in (FramePresenter's).
    Overlay(const GpuContext& gpu, const Window& window, vk::RenderPass pass, std::uint32_t imageCount);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    void newFrame();                     // before the frame's ImGui calls
    void record(vk::CommandBuffer cmd);  // ends ImGui's frame and draws it, inside the render pass
    void skip();                         // ends ImGui's frame when nothing is shown

private:
    vk::raii::DescriptorPool pool = nullptr; // the font's descriptor set
};

} // namespace hart
