// Test hooks for the fault paths, so tests can check that each site gives one clear line
// and no output: with HART_FAIL_DEVICE_ALLOCATION=N in the environment, the N-th device memory
// allocation of the process fails as if the device were out of memory; with
// HART_FAIL_DEVICE_LOST=N, the N-th queue submission reports the device lost; with
// HART_FAIL_SUBGROUP_OPS=1, the device is taken to lack subgroup ballot and vote in compute; with
// HART_MAX_STORAGE_BUFFER_RANGE=BYTES, its maxStorageBufferRange is taken as at most BYTES, so that
// a test scene of kilobytes needs the split storage a real one needs gigabytes for.
#pragma once

#include <cstdint>

namespace hart {

// Called just before each device memory allocation; throws vk::OutOfDeviceMemoryError when due.
void simulateAllocationFault();

// Called just before each queue submission; throws vk::DeviceLostError when due.
void simulateDeviceLoss();

// Whether to take the device as lacking the compute paths' subgroup operations.
bool simulateMissingSubgroupOps();

// The device's maxStorageBufferRange, or the simulated one where that is lower.
std::uint64_t simulatedStorageBufferRange(std::uint64_t deviceLimit);

} // namespace hart
