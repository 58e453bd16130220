#include "fault_injection.h"

#include <atomic>
#include <cstdlib>

#include <vulkan/vulkan_raii.hpp>

namespace hart {
namespace {

long failingAllocation() {
    const char* value = std::getenv("HART_FAIL_DEVICE_ALLOCATION");
    return value ? std::strtol(value, nullptr, 10) : 0;
}

} // namespace

void simulateAllocationFault() {
    static const long failing = failingAllocation();
    static std::atomic<long> count{0};
    if (failing > 0 && ++count == failing) throw vk::OutOfDeviceMemoryError("HART_FAIL_DEVICE_ALLOCATION");
}

} // namespace hart
