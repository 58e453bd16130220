#include "demo/swapchain.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hart {

vk::SurfaceFormatKHR chooseSurfaceFormat(const GpuContext& gpu, const vk::raii::SurfaceKHR& surface) {
    const std::vector<vk::SurfaceFormatKHR> formats = gpu.physicalDevice.getSurfaceFormatsKHR(*surface);
    for (const vk::Format wanted : {vk::Format::eB8G8R8A8Unorm, vk::Format::eR8G8B8A8Unorm}) {
        for (const vk::SurfaceFormatKHR& f : formats) {
            if (f.format == wanted && f.colorSpace == vk::ColorSpaceKHR::eSrgbNonlinear) return f;
        }
    }
    throw std::runtime_error("the window's surface offers no B8G8R8A8 or R8G8B8A8 UNORM format");
}

vk::Extent2D surfaceExtent(const GpuContext& gpu, const vk::raii::SurfaceKHR& surface, vk::Extent2D framebuffer) {
    const vk::SurfaceCapabilitiesKHR caps = gpu.physicalDevice.getSurfaceCapabilitiesKHR(*surface);
    if (caps.currentExtent.width != std::numeric_limits<std::uint32_t>::max()) return caps.currentExtent;
    return {std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
            std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
}

Swapchain::Swapchain(const GpuContext& gpu, const vk::raii::SurfaceKHR& surface, vk::SurfaceFormatKHR format, vk::Extent2D wanted,
                     vk::SwapchainKHR old)
    : extent(surfaceExtent(gpu, surface, wanted)) {
    const vk::SurfaceCapabilitiesKHR caps = gpu.physicalDevice.getSurfaceCapabilitiesKHR(*surface);
    const vk::ImageUsageFlags usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferDst;
    if ((caps.supportedUsageFlags & usage) != usage) {
        throw std::runtime_error("the window's surface cannot take blits (no TRANSFER_DST usage)");
    }
    // Mailbox shows the newest frame without waiting for vertical blank; FIFO is always there.
    const std::vector<vk::PresentModeKHR> modes = gpu.physicalDevice.getSurfacePresentModesKHR(*surface);
    const bool mailbox = std::find(modes.begin(), modes.end(), vk::PresentModeKHR::eMailbox) != modes.end();
    const vk::CompositeAlphaFlagBitsKHR alpha = (caps.supportedCompositeAlpha & vk::CompositeAlphaFlagBitsKHR::eOpaque)
                                                    ? vk::CompositeAlphaFlagBitsKHR::eOpaque
                                                    : vk::CompositeAlphaFlagBitsKHR::eInherit;
    std::uint32_t imageCount = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);

    swapchain = vk::raii::SwapchainKHR(gpu.device, vk::SwapchainCreateInfoKHR{
        .surface = *surface,
        .minImageCount = imageCount,
        .imageFormat = format.format,
        .imageColorSpace = format.colorSpace,
        .imageExtent = extent,
        .imageArrayLayers = 1,
        .imageUsage = usage,
        .imageSharingMode = vk::SharingMode::eExclusive,
        .preTransform = caps.currentTransform,
        .compositeAlpha = alpha,
        .presentMode = mailbox ? vk::PresentModeKHR::eMailbox : vk::PresentModeKHR::eFifo,
        .clipped = VK_TRUE,
        .oldSwapchain = old});
    images = swapchain.getImages();
    for (const vk::Image image : images) {
        views.emplace_back(gpu.device, vk::ImageViewCreateInfo{
            .image = image,
            .viewType = vk::ImageViewType::e2D,
            .format = format.format,
            .subresourceRange = {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}});
    }
}

} // namespace hart
