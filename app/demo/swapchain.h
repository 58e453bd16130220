// A swapchain for the window's surface: its images, their views, and the choices behind it
// (a UNORM format, so the trace's bytes reach the screen as they reach the PNG).
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/gpu_context.h"

namespace hart {

// B8G8R8A8 or R8G8B8A8 UNORM in the sRGB colour space; throws when the surface offers neither.
vk::SurfaceFormatKHR chooseSurfaceFormat(const GpuContext& gpu, const vk::raii::SurfaceKHR& surface);

struct Swapchain {
    // wanted: the framebuffer size, used when the surface leaves the extent to us. old: the
    // swapchain this one replaces (may be null). Throws when the surface cannot be a blit target.
    Swapchain(const GpuContext& gpu, const vk::raii::SurfaceKHR& surface, vk::SurfaceFormatKHR format, vk::Extent2D wanted,
              vk::SwapchainKHR old);

    vk::Extent2D extent;
    vk::raii::SwapchainKHR swapchain = nullptr;
    std::vector<vk::Image> images;
    std::vector<vk::raii::ImageView> views;
};

// The extent a swapchain for this surface would get now; 0 x 0 while the window is minimized.
vk::Extent2D surfaceExtent(const GpuContext& gpu, const vk::raii::SurfaceKHR& surface, vk::Extent2D framebuffer);

} // namespace hart
