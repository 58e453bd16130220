// The window's frame: wait for the previous one, acquire a swapchain image, blit the trace into it
// (scaled to the window), draw the overlay over it in a render pass, present. The swapchain is
// recreated when it is out of date or the window changed size; nothing is shown while minimized.
// One frame in flight: the renderer draws each trace synchronously anyway.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "gpu/gpu_context.h"
#include "demo/swapchain.h"

namespace hart {

class Window;

// An image to show, in eTransferSrcOptimal, written by an earlier submission on this queue.
struct BlitSource {
    vk::Image image;
    vk::Extent2D extent;
    vk::PipelineStageFlags2 writeStages; // of its last write and of the barrier that left it in eTransferSrcOptimal
    vk::AccessFlags2 writeAccess;        // of its last write
};

class FramePresenter {
public:
    FramePresenter(const GpuContext& gpu, const Window& window, vk::raii::SurfaceKHR surface);
    ~FramePresenter(); // waits for the device: the last frame may still be in flight
    FramePresenter(const FramePresenter&) = delete;
    FramePresenter& operator=(const FramePresenter&) = delete;

    vk::RenderPass renderPass() const { return *pass; }
    std::uint32_t imageCount() const { return firstImageCount; }

    // Waits until the previous frame's commands are done (its reads of the last source too), then
    // acquires an image. Returns the size to draw at, or nullopt when nothing can be shown now.
    std::optional<vk::Extent2D> beginFrame();
    // After beginFrame returned a size: records the blit and the overlay, submits, presents.
    void endFrame(const BlitSource& source, const std::function<void(vk::CommandBuffer)>& drawOverlay);

private:
    void recreate(vk::Extent2D framebuffer);
    void record(const BlitSource& source, const std::function<void(vk::CommandBuffer)>& drawOverlay) const;

    // Declared in creation order; vk::raii destroys in reverse.
    const GpuContext& gpu;
    const Window& window;
    vk::raii::SurfaceKHR surface;
    vk::SurfaceFormatKHR format;
    vk::raii::RenderPass pass = nullptr;
    std::unique_ptr<Swapchain> swapchain;
    std::vector<vk::raii::Framebuffer> framebuffers;
    std::vector<vk::raii::Semaphore> renderDone; // one per swapchain image: reused only after its present
    vk::raii::Semaphore imageAcquired = nullptr;
    vk::raii::CommandBuffer commands = nullptr;
    vk::raii::Fence frameDone = nullptr;
    std::uint32_t firstImageCount = 0;
    std::uint32_t imageIndex = 0;
    bool outOfDate = false;
};

} // namespace hart
