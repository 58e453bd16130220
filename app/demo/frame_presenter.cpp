#include "demo/frame_presenter.h"

#include <stdexcept>

#include "gpu/image_barrier.h"
#include "demo/window.h"

namespace hart {
namespace {

vk::raii::RenderPass createOverlayPass(const GpuContext& gpu, vk::Format format) {
    // The blit fills the image first: load it, draw the overlay over it, hand it to presentation.
    const vk::AttachmentDescription color{.format = format, .samples = vk::SampleCountFlagBits::e1,
                                          .loadOp = vk::AttachmentLoadOp::eLoad, .storeOp = vk::AttachmentStoreOp::eStore,
                                          .stencilLoadOp = vk::AttachmentLoadOp::eDontCare,
                                          .stencilStoreOp = vk::AttachmentStoreOp::eDontCare,
                                          .initialLayout = vk::ImageLayout::eTransferDstOptimal,
                                          .finalLayout = vk::ImageLayout::ePresentSrcKHR};
    const vk::AttachmentReference reference{.attachment = 0, .layout = vk::ImageLayout::eColorAttachmentOptimal};
    const vk::SubpassDescription subpass{.pipelineBindPoint = vk::PipelineBindPoint::eGraphics, .colorAttachmentCount = 1,
                                         .pColorAttachments = &reference};
    const std::array dependencies{
        vk::SubpassDependency{.srcSubpass = VK_SUBPASS_EXTERNAL, .dstSubpass = 0,
                              .srcStageMask = vk::PipelineStageFlagBits::eTransfer,
                              .dstStageMask = vk::PipelineStageFlagBits::eColorAttachmentOutput,
                              .srcAccessMask = vk::AccessFlagBits::eTransferWrite,
                              .dstAccessMask = vk::AccessFlagBits::eColorAttachmentRead | vk::AccessFlagBits::eColorAttachmentWrite},
        vk::SubpassDependency{.srcSubpass = 0, .dstSubpass = VK_SUBPASS_EXTERNAL,
                              .srcStageMask = vk::PipelineStageFlagBits::eColorAttachmentOutput,
                              .dstStageMask = vk::PipelineStageFlagBits::eBottomOfPipe,
                              .srcAccessMask = vk::AccessFlagBits::eColorAttachmentWrite,
                              .dstAccessMask = {}},
    };
    return vk::raii::RenderPass(gpu.device, vk::RenderPassCreateInfo{
        .attachmentCount = 1, .pAttachments = &color, .subpassCount = 1, .pSubpasses = &subpass,
        .dependencyCount = static_cast<std::uint32_t>(dependencies.size()), .pDependencies = dependencies.data()});
}


vk::Offset3D corner(vk::Extent2D e) { return {static_cast<std::int32_t>(e.width), static_cast<std::int32_t>(e.height), 1}; }

} // namespace

FramePresenter::FramePresenter(const GpuContext& context, const Window& w, vk::raii::SurfaceKHR windowSurface)
    : gpu(context), window(w), surface(std::move(windowSurface)) {
    if (!gpu.physicalDevice.getSurfaceSupportKHR(gpu.queueFamily, *surface)) {
        throw std::runtime_error(gpu.info.name + ": its graphics queue cannot present to this window");
    }
    format = chooseSurfaceFormat(gpu, surface);
    pass = createOverlayPass(gpu, format.format);
    vk::raii::CommandBuffers allocated(gpu.device, vk::CommandBufferAllocateInfo{
        .commandPool = *gpu.commandPool, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
    commands = std::move(allocated.front());
    frameDone = vk::raii::Fence(gpu.device, vk::FenceCreateInfo{.flags = vk::FenceCreateFlagBits::eSignaled});
    recreate(window.framebufferSize());
    firstImageCount = static_cast<std::uint32_t>(swapchain ? swapchain->images.size() : 3);
}

FramePresenter::~FramePresenter() { gpu.device.waitIdle(); }

void FramePresenter::recreate(vk::Extent2D framebuffer) {
    gpu.device.waitIdle(); // nothing in flight may still use the old images or semaphores
    framebuffers.clear();
    renderDone.clear();
    const vk::Extent2D extent = surfaceExtent(gpu, surface, framebuffer);
    if (extent.width == 0 || extent.height == 0) {
        swapchain.reset();
        return;
    }
    std::unique_ptr<Swapchain> old = std::move(swapchain);
    swapchain = std::make_unique<Swapchain>(gpu, surface, format, framebuffer, old ? *old->swapchain : vk::SwapchainKHR{});
    old.reset();
    for (const vk::raii::ImageView& view : swapchain->views) {
        const vk::ImageView attachment = *view;
        framebuffers.emplace_back(gpu.device, vk::FramebufferCreateInfo{
            .renderPass = *pass, .attachmentCount = 1, .pAttachments = &attachment,
            .width = swapchain->extent.width, .height = swapchain->extent.height, .layers = 1});
        renderDone.emplace_back(gpu.device, vk::SemaphoreCreateInfo{});
    }
    imageAcquired = vk::raii::Semaphore(gpu.device, vk::SemaphoreCreateInfo{});
    outOfDate = false;
}

std::optional<vk::Extent2D> FramePresenter::beginFrame() {
    if (gpu.device.waitForFences(*frameDone, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess) {
        throw std::runtime_error("timed out waiting for the previous frame");
    }
    const vk::Extent2D framebuffer = window.framebufferSize();
    if (framebuffer.width == 0 || framebuffer.height == 0) return std::nullopt; // minimized
    if (outOfDate || !swapchain || swapchain->extent != surfaceExtent(gpu, surface, framebuffer)) recreate(framebuffer);
    if (!swapchain) return std::nullopt;
    try {
        const auto [result, index] = swapchain->swapchain.acquireNextImage(UINT64_MAX, *imageAcquired);
        if (result == vk::Result::eSuboptimalKHR) outOfDate = true; // still presentable: recreate after this frame
        imageIndex = index;
    } catch (const vk::OutOfDateKHRError&) {
        outOfDate = true;
        return std::nullopt;
    }
    return swapchain->extent;
}

void FramePresenter::record(const BlitSource& source, const std::function<void(vk::CommandBuffer)>& drawOverlay) const {
    const vk::CommandBuffer cmd = *commands;
    const vk::Image target = swapchain->images[imageIndex];
    const vk::Extent2D extent = swapchain->extent;
    // The acquire semaphore is waited on at the transfer stage; this barrier's source scope chains with it.
    recordImageBarrier(cmd, target, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal,
                 vk::PipelineStageFlagBits2::eAllTransfer, {}, vk::PipelineStageFlagBits2::eBlit, vk::AccessFlagBits2::eTransferWrite);
    recordImageBarrier(cmd, source.image, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::eTransferSrcOptimal,
                 source.writeStages, source.writeAccess, vk::PipelineStageFlagBits2::eBlit, vk::AccessFlagBits2::eTransferRead);
    const vk::ImageSubresourceLayers layers{vk::ImageAspectFlagBits::eColor, 0, 0, 1};
    const vk::ImageBlit region{.srcSubresource = layers, .srcOffsets = {{vk::Offset3D{0, 0, 0}, corner(source.extent)}},
                               .dstSubresource = layers, .dstOffsets = {{vk::Offset3D{0, 0, 0}, corner(extent)}}};
    const bool sameSize = source.extent == extent;
    cmd.blitImage(source.image, vk::ImageLayout::eTransferSrcOptimal, target, vk::ImageLayout::eTransferDstOptimal, region,
                  sameSize ? vk::Filter::eNearest : vk::Filter::eLinear);

    cmd.beginRenderPass(vk::RenderPassBeginInfo{.renderPass = *pass, .framebuffer = *framebuffers[imageIndex],
                                                .renderArea = {{0, 0}, extent}},
                        vk::SubpassContents::eInline);
    drawOverlay(cmd);
    cmd.endRenderPass();
}

void FramePresenter::endFrame(const BlitSource& source, const std::function<void(vk::CommandBuffer)>& drawOverlay) {
    commands.reset();
    commands.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    record(source, drawOverlay);
    commands.end();

    gpu.device.resetFences(*frameDone);
    const vk::SemaphoreSubmitInfo wait{.semaphore = *imageAcquired, .stageMask = vk::PipelineStageFlagBits2::eAllTransfer};
    const vk::SemaphoreSubmitInfo signal{.semaphore = *renderDone[imageIndex], .stageMask = vk::PipelineStageFlagBits2::eAllCommands};
    const vk::CommandBufferSubmitInfo commandInfo{.commandBuffer = *commands};
    gpu.queue.submit2(vk::SubmitInfo2{.waitSemaphoreInfoCount = 1, .pWaitSemaphoreInfos = &wait,
                                      .commandBufferInfoCount = 1, .pCommandBufferInfos = &commandInfo,
                                      .signalSemaphoreInfoCount = 1, .pSignalSemaphoreInfos = &signal},
                      *frameDone);

    const vk::Semaphore presentWait = *renderDone[imageIndex];
    const vk::SwapchainKHR chain = *swapchain->swapchain;
    try {
        const vk::Result result = gpu.queue.presentKHR(vk::PresentInfoKHR{
            .waitSemaphoreCount = 1, .pWaitSemaphores = &presentWait, .swapchainCount = 1, .pSwapchains = &chain,
            .pImageIndices = &imageIndex});
        if (result == vk::Result::eSuboptimalKHR) outOfDate = true;
    } catch (const vk::OutOfDateKHRError&) {
        outOfDate = true;
    }
}

} // namespace hart
