// A buffer with its own memory. Host-visible buffers stay mapped for their whole life.
#pragma once

#include <cstring>
#include <span>
#include <string>

#include "gpu/gpu_context.h"

namespace hart {

struct GpuBuffer {
    vk::raii::Buffer buffer = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
    vk::DeviceSize size = 0;
    void* mapped = nullptr; // null unless host-visible

    template <class T>
    std::span<const T> view() const { return {static_cast<const T*>(mapped), size / sizeof(T)}; }
    // The mapped memory to write in place (an upload made without a copy of its own).
    template <class T>
    std::span<T> mappedSpan() { return {static_cast<T*>(mapped), size / sizeof(T)}; }
};

// Host-visible, coherent: for uploads the CPU writes and results the CPU reads. Prefers
// device-local memory where the device has host-visible VRAM. `what` names the buffer in errors.
GpuBuffer createHostBuffer(const GpuContext& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage, const std::string& what);

// Device-local, not mapped: for data only shaders read and write (the tiled path's lists).
GpuBuffer createDeviceBuffer(const GpuContext& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage, const std::string& what);

// Throws std::runtime_error, naming `what` and the limit, when bytes exceed the device's
// maxStorageBufferRange (what one storage-buffer binding can see).
void checkStorageBufferRange(const GpuContext& gpu, std::uint64_t bytes, const std::string& what);

// A barrier making writes by `stages` (of kind `access`) visible to host reads of mapped memory,
// recorded before a readback's fence is waited on.
void recordHostReadBarrier(vk::CommandBuffer commands, vk::PipelineStageFlags2 stages, vk::AccessFlags2 access);

template <class T>
GpuBuffer createHostBufferWith(const GpuContext& gpu, std::span<const T> data, vk::BufferUsageFlags usage, const std::string& what) {
    GpuBuffer b = createHostBuffer(gpu, data.size_bytes(), usage, what);
    std::memcpy(b.mapped, data.data(), data.size_bytes());
    return b;
}

} // namespace hart
