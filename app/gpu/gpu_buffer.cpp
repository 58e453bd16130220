#include "gpu/gpu_buffer.h"

#include <stdexcept>

#include "gpu/fault_injection.h"

namespace hart {

void checkStorageBufferRange(const GpuContext& gpu, std::uint64_t bytes, const std::string& what) {
    if (bytes > gpu.info.maxStorageBufferRange) {
        throw std::runtime_error(what + " needs " + std::to_string(bytes >> 20) + " MiB, more than this device's maxStorageBufferRange of " +
                                 std::to_string(gpu.info.maxStorageBufferRange >> 20) + " MiB");
    }
}

void recordHostReadBarrier(vk::CommandBuffer commands, vk::PipelineStageFlags2 stages, vk::AccessFlags2 access) {
    const vk::MemoryBarrier2 toHost{.srcStageMask = stages, .srcAccessMask = access, .dstStageMask = vk::PipelineStageFlagBits2::eHost,
                                    .dstAccessMask = vk::AccessFlagBits2::eHostRead};
    commands.pipelineBarrier2(vk::DependencyInfo{.memoryBarrierCount = 1, .pMemoryBarriers = &toHost});
}

namespace {

GpuBuffer allocateBuffer(const GpuContext& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage, vk::MemoryPropertyFlags required,
                         vk::MemoryPropertyFlags preferred, const std::string& what) {
    GpuBuffer b;
    b.size = size;
    try {
        b.buffer = vk::raii::Buffer(gpu.device, vk::BufferCreateInfo{.size = size, .usage = usage});
        const vk::MemoryRequirements req = b.buffer.getMemoryRequirements();
        simulateAllocationFault();
        b.memory = vk::raii::DeviceMemory(gpu.device, vk::MemoryAllocateInfo{
            .allocationSize = req.size, .memoryTypeIndex = gpu.memoryType(req.memoryTypeBits, required, preferred)});
    } catch (const vk::OutOfDeviceMemoryError&) {
        throw std::runtime_error("out of device memory allocating " + std::to_string(size >> 20) + " MiB for " + what);
    } catch (const vk::OutOfHostMemoryError&) {
        throw std::runtime_error("out of host memory allocating " + std::to_string(size >> 20) + " MiB for " + what);
    }
    b.buffer.bindMemory(*b.memory, 0);
    return b;
}

} // namespace

GpuBuffer createHostBuffer(const GpuContext& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage, const std::string& what) {
    GpuBuffer b = allocateBuffer(gpu, size, usage, vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent,
                                 vk::MemoryPropertyFlagBits::eDeviceLocal, what);
    b.mapped = b.memory.mapMemory(0, VK_WHOLE_SIZE);
    return b;
}

GpuBuffer createDeviceBuffer(const GpuContext& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage, const std::string& what) {
    return allocateBuffer(gpu, size, usage, vk::MemoryPropertyFlagBits::eDeviceLocal, {}, what);
}

} // namespace hart
