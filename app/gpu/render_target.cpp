#include "gpu/render_target.h"

#include <stdexcept>
#include <string>

#include "gpu/fault_injection.h"

namespace hart {

RenderTarget::RenderTarget(const GpuContext& gpu, std::uint32_t w, std::uint32_t h) : width(w), height(h) {
    const std::uint32_t limit = gpu.info.maxImageDimension2D;
    if (w == 0 || h == 0 || w > limit || h > limit) {
        throw std::runtime_error("image size " + std::to_string(w) + "x" + std::to_string(h) +
                                 " is outside this device's limit of 1.." + std::to_string(limit) + " per side");
    }
    image = vk::raii::Image(gpu.device, vk::ImageCreateInfo{
        .imageType = vk::ImageType::e2D,
        .format = kColorFormat,
        .extent = {w, h, 1},
        .mipLevels = 1,
        .arrayLayers = 1,
        .samples = vk::SampleCountFlagBits::e1,
        .tiling = vk::ImageTiling::eOptimal,
        // Colour attachment for the fragment path, storage for the compute path.
        .usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc,
        .initialLayout = vk::ImageLayout::eUndefined});
    const vk::MemoryRequirements req = image.getMemoryRequirements();
    try {
        simulateAllocationFault();
        memory = vk::raii::DeviceMemory(gpu.device, vk::MemoryAllocateInfo{
            .allocationSize = req.size,
            .memoryTypeIndex = gpu.memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal)});
    } catch (const vk::OutOfDeviceMemoryError&) {
        throw std::runtime_error("out of device memory allocating the " + std::to_string(w) + "x" + std::to_string(h) + " colour target");
    }
    image.bindMemory(*memory, 0);
    view = vk::raii::ImageView(gpu.device, vk::ImageViewCreateInfo{
        .image = *image,
        .viewType = vk::ImageViewType::e2D,
        .format = kColorFormat,
        .subresourceRange = {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}});
}

} // namespace hart
