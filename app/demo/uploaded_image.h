// An RGBA8 image the host fills and the device shows: the evaluation heatmap, made on the host
// from the renderer's per-pixel counts (cost_heatmap), goes to the window through it.
#pragma once

#include <memory>

#include "demo/frame_presenter.h"
#include "gpu/gpu_buffer.h"
#include "util/image_io.h"

namespace hart {

class UploadedImage {
public:
    explicit UploadedImage(const GpuContext& gpu);

    // Copies the pixels to the device and waits; the image's previous contents must no longer be
    // read (FramePresenter::beginFrame waited for the last frame).
    void upload(const Rgba8Image& pixels);
    BlitSource source() const;

private:
    const GpuContext& gpu;
    vk::Extent2D extent;
    GpuBuffer staging;
    vk::raii::Image image = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
};

} // namespace hart
