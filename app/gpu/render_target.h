// The offscreen colour image the trace pass draws into.
#pragma once

#include <cstdint>

#include "gpu/gpu_context.h"

namespace hart {

inline constexpr vk::Format kColorFormat = vk::Format::eR8G8B8A8Unorm;

struct RenderTarget {
    RenderTarget(const GpuContext& gpu, std::uint32_t width, std::uint32_t height);

    std::uint32_t width;
    std::uint32_t height;
    vk::raii::Image image = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
    vk::raii::ImageView view = nullptr;
};

} // namespace hart
