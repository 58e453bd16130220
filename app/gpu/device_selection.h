// Choosing a physical device: a pure function over what the instance reports, so it is testable
// without a GPU.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.hpp>

namespace hart {

struct DeviceCandidate {
    std::string name;
    vk::PhysicalDeviceType type;
    std::uint32_t apiVersion;
    bool hasGraphicsQueue;
};

// Empty selector: the first discrete GPU, else integrated, else virtual, else CPU (lavapipe).
// Otherwise a decimal index into candidates, or a case-insensitive substring of the name.
// Devices below Vulkan 1.3 or without a graphics queue are never chosen.
// Throws std::runtime_error with one line naming the selector and listing the devices.
std::size_t selectDevice(std::span<const DeviceCandidate> candidates, std::string_view selector);

} // namespace hart
