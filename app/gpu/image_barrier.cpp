#include "gpu/image_barrier.h"

namespace hart {

void recordImageBarrier(vk::CommandBuffer commands, vk::Image image, vk::ImageLayout from, vk::ImageLayout to,
                        vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess, vk::PipelineStageFlags2 dstStage,
                        vk::AccessFlags2 dstAccess) {
    const vk::ImageMemoryBarrier2 barrier{.srcStageMask = srcStage, .srcAccessMask = srcAccess, .dstStageMask = dstStage,
                                          .dstAccessMask = dstAccess, .oldLayout = from, .newLayout = to,
                                          .image = image, .subresourceRange = {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}};
    commands.pipelineBarrier2(vk::DependencyInfo{.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier});
}

} // namespace hart
