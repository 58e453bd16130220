#include "demo/uploaded_image.h"

#include <cstring>

#include "gpu/image_barrier.h"
#include "gpu/render_target.h"

namespace hart {

UploadedImage::UploadedImage(const GpuContext& context) : gpu(context) {}

void UploadedImage::upload(const Rgba8Image& pixels) {
    if (!*image || extent.width != pixels.width || extent.height != pixels.height) {
        extent = vk::Extent2D{pixels.width, pixels.height};
        image = vk::raii::Image(gpu.device, vk::ImageCreateInfo{
            .imageType = vk::ImageType::e2D,
            .format = kColorFormat,
            .extent = {extent.width, extent.height, 1},
            .mipLevels = 1,
            .arrayLayers = 1,
            .samples = vk::SampleCountFlagBits::e1,
            .tiling = vk::ImageTiling::eOptimal,
            .usage = vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc,
            .initialLayout = vk::ImageLayout::eUndefined});
        const vk::MemoryRequirements req = image.getMemoryRequirements();
        memory = vk::raii::DeviceMemory(gpu.device, vk::MemoryAllocateInfo{
            .allocationSize = req.size,
            .memoryTypeIndex = gpu.memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal)});
        image.bindMemory(*memory, 0);
        staging = createHostBuffer(gpu, pixels.pixels.size(), vk::BufferUsageFlagBits::eTransferSrc, "the heatmap upload buffer");
    }
    std::memcpy(staging.mapped, pixels.pixels.data(), pixels.pixels.size());
    gpu.submitAndWait("an image upload", [&](vk::CommandBuffer cmd) {
        recordImageBarrier(cmd, *image, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal, vk::PipelineStageFlagBits2::eBlit,
                     {}, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite);
        const vk::BufferImageCopy region{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                         .imageExtent = {extent.width, extent.height, 1}};
        cmd.copyBufferToImage(*staging.buffer, *image, vk::ImageLayout::eTransferDstOptimal, region);
        recordImageBarrier(cmd, *image, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eTransferSrcOptimal,
                     vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite, vk::PipelineStageFlagBits2::eBlit,
                     vk::AccessFlagBits2::eTransferRead);
    });
}

BlitSource UploadedImage::source() const {
    return {*image, extent, vk::PipelineStageFlagBits2::eCopy | vk::PipelineStageFlagBits2::eBlit, vk::AccessFlagBits2::eTransferWrite};
}

} // namespace hart
