// A test hook for the fault paths (issue 8): with HART_FAIL_DEVICE_ALLOCATION=N in the
// environment, the N-th device memory allocation of the process fails as if the device were out
// of memory, so tests can check that every allocation site gives one clear line and no output.
#pragma once

namespace hart {

// Called just before each device memory allocation; throws vk::OutOfDeviceMemoryError when due.
void simulateAllocationFault();

} // namespace hart
