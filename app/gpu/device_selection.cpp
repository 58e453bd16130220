#include "gpu/device_selection.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace hart {
namespace {

int typeRank(vk::PhysicalDeviceType type) {
    switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu: return 0;
    case vk::PhysicalDeviceType::eIntegratedGpu: return 1;
    case vk::PhysicalDeviceType::eVirtualGpu: return 2;
    case vk::PhysicalDeviceType::eCpu: return 3;
    default: return 4;
    }
}

bool usable(const DeviceCandidate& c) { return c.apiVersion >= VK_API_VERSION_1_3 && c.hasGraphicsQueue; }

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return out;
}

std::string listing(std::span<const DeviceCandidate> candidates) {
    std::string out;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (i) out += ", ";
        out += std::to_string(i) + ": " + candidates[i].name;
        if (!usable(candidates[i])) out += " (unusable: needs Vulkan 1.3 and a graphics queue)";
    }
    return out.empty() ? "none" : out;
}

} // namespace

std::size_t selectDevice(std::span<const DeviceCandidate> candidates, std::string_view selector) {
    if (candidates.empty()) {
        throw std::runtime_error("no Vulkan device found (install mesa-vulkan-drivers for lavapipe: tools/install-deps.sh)");
    }
    if (selector.empty()) {
        std::size_t best = candidates.size();
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (!usable(candidates[i])) continue;
            if (best == candidates.size() || typeRank(candidates[i].type) < typeRank(candidates[best].type)) best = i;
        }
        if (best == candidates.size()) throw std::runtime_error("no usable Vulkan device; devices: " + listing(candidates));
        return best;
    }
    std::size_t index = 0;
    const auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), index);
    const bool isIndex = ec == std::errc() && end == selector.data() + selector.size();
    if (isIndex) {
        if (index >= candidates.size()) {
            throw std::runtime_error("--device " + std::string(selector) + ": no device with that index; devices: " + listing(candidates));
        }
    } else {
        const std::string wanted = lower(selector);
        index = candidates.size();
        for (std::size_t i = 0; i < candidates.size() && index == candidates.size(); ++i) {
            if (lower(candidates[i].name).find(wanted) != std::string::npos) index = i;
        }
        if (index == candidates.size()) {
            throw std::runtime_error("--device " + std::string(selector) + ": no device name contains it; devices: " + listing(candidates));
        }
    }
    if (!usable(candidates[index])) {
        throw std::runtime_error("--device " + std::string(selector) + ": " + candidates[index].name + " needs Vulkan 1.3 and a graphics queue");
    }
    return index;
}

} // namespace hart
