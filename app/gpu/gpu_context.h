// The Vulkan instance, the chosen device and its queue: what every renderer needs first.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/pipeline_store.h"

namespace hart {

struct GpuContextOptions {
    std::string deviceSelector; // --device NAME|INDEX; empty picks the best (device_selection.h)
    bool validation = false;    // enable VK_LAYER_KHRONOS_validation (also on when HART_VALIDATION=1)
    // For a window (hart-demo); empty for the headless tools. Extra extensions to enable, and a test
    // the queue family must pass too (e.g. presentation support): devices without one are unusable.
    std::vector<std::string> instanceExtensions = {};
    std::vector<std::string> deviceExtensions = {};
    std::function<bool(vk::Instance, vk::PhysicalDevice, std::uint32_t queueFamily)> queueFamilyFilter = {};
};

struct DeviceInfo {
    std::string name;           // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driver;         // driverName + driverInfo, e.g. "llvmpipe Mesa 25.0.7 (LLVM 15.0.6)"
    std::string apiVersion;     // e.g. "1.4.305"
    bool isLavapipe = false;
    int mesaMajor = 0;          // 0 when not Mesa
    float timestampPeriodNs = 0.0f;
    std::uint32_t timestampValidBits = 0;
    std::uint64_t maxStorageBufferRange = 0; // or HART_MAX_STORAGE_BUFFER_RANGE where lower (fault_injection.h)
    std::uint64_t minStorageBufferOffsetAlignment = 0;
    // shaderStorageBufferArrayNonUniformIndexing: what a scene beyond one storage binding needs
    // (render/storage_chunks.h); lavapipe and desktop GPUs have it, Vulkan 1.3 does not promise it.
    bool storageBufferArrayNonUniformIndexing = false;
    std::uint32_t maxImageDimension2D = 0;
    // Subgroup ballot and vote in compute shaders: the compute paths' shader uses them (the tiled
    // path's shared list reads); Vulkan 1.3 guarantees only basic subgroup operations.
    bool computeSubgroupBallotVote = false;
};

// Validation messages seen so far; shared with the debug callback, which may run on any thread.
struct ValidationLog {
    std::atomic<std::uint32_t> count{0};
};

class GpuContext {
public:
    explicit GpuContext(const GpuContextOptions& options);

    // Members are declared in creation order; vk::raii destroys them in reverse.
    std::unique_ptr<ValidationLog> validationLog = std::make_unique<ValidationLog>();
    vk::raii::Context context;
    vk::raii::Instance instance = nullptr;
    vk::raii::DebugUtilsMessengerEXT messenger = nullptr;
    vk::raii::PhysicalDevice physicalDevice = nullptr;
    std::uint32_t queueFamily = 0;
    vk::raii::Device device = nullptr;
    vk::raii::Queue queue = nullptr;
    vk::raii::CommandPool commandPool = nullptr;
    // Every pipeline made on this device, for its lifetime (destroyed before it, being declared after).
    std::unique_ptr<PipelineStore> pipelines = std::make_unique<PipelineStore>();
    DeviceInfo info;

    bool validationEnabled() const { return static_cast<bool>(*messenger); }
    std::uint32_t validationMessages() const { return validationLog->count.load(); }

    // A memory type index with all of `required` (and `preferred` when some type has it).
    std::uint32_t memoryType(std::uint32_t typeBits, vk::MemoryPropertyFlags required,
                             vk::MemoryPropertyFlags preferred = {}) const;

    // Records with `record`, submits, and waits: for one-off jobs (probes); `what` names the job.
    template <class Record>
    void submitAndWait(const char* what, Record&& record) const;

    // Submits recorded `commands`, signalling the unsignalled `fence`, and waits for it. Every
    // submission of hart_core goes through here (the demo's presenter submits its own, with
    // semaphores), so a lost device (a driver crash, a GPU reset) always gives the same one-line
    // std::runtime_error naming `what` was running.
    void submitAndWait(const vk::raii::CommandBuffer& commands, const vk::raii::Fence& fence, const char* what) const;

private:
    vk::raii::CommandBuffer beginOneTime() const;
};

template <class Record>
void GpuContext::submitAndWait(const char* what, Record&& record) const {
    vk::raii::CommandBuffer commands = beginOneTime();
    record(*commands);
    commands.end();
    submitAndWait(commands, vk::raii::Fence(device, vk::FenceCreateInfo{}), what);
}

// A one-line warning when the device is an old lavapipe (Mesa < 25), else empty.
std::string driverWarning(const DeviceInfo& info);

} // namespace hart
