#include "gpu/fault_injection.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>

#include <vulkan/vulkan_raii.hpp>

namespace hart {
namespace {

long countFromEnvironment(const char* name) {
    const char* value = std::getenv(name);
    return value ? std::strtol(value, nullptr, 10) : 0;
}

} // namespace

void simulateAllocationFault() {
    static const long failing = countFromEnvironment("HART_FAIL_DEVICE_ALLOCATION");
    static std::atomic<long> count{0};
    if (failing > 0 && ++count == failing) throw vk::OutOfDeviceMemoryError("HART_FAIL_DEVICE_ALLOCATION");
}

void simulateDeviceLoss() {
    static const long failing = countFromEnvironment("HART_FAIL_DEVICE_LOST");
    static std::atomic<long> count{0};
    if (failing > 0 && ++count == failing) throw vk::DeviceLostError("HART_FAIL_DEVICE_LOST");
}

bool simulateMissingSubgroupOps() { return countFromEnvironment("HART_FAIL_SUBGROUP_OPS") > 0; }

std::uint64_t simulatedStorageBufferRange(std::uint64_t deviceLimit) {
    const long simulated = countFromEnvironment("HART_MAX_STORAGE_BUFFER_RANGE");
    return simulated > 0 ? std::min(deviceLimit, static_cast<std::uint64_t>(simulated)) : deviceLimit;
}

} // namespace hart
