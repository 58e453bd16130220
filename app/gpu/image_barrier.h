// One layout transition of a whole single-mip colour image, as a synchronization2 barrier: the
// renderer, the demo's blit and its heatmap upload all move colour images between the same layouts.
#pragma once

#include <vulkan/vulkan_raii.hpp>

namespace hart {

void recordImageBarrier(vk::CommandBuffer commands, vk::Image image, vk::ImageLayout from, vk::ImageLayout to,
                        vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess, vk::PipelineStageFlags2 dstStage,
                        vk::AccessFlags2 dstAccess);

} // namespace hart
