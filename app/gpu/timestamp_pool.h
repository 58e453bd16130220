// GPU time between two timestamps, masked by timestampValidBits and scaled by timestampPeriod.
#pragma once

#include "gpu/gpu_context.h"

namespace hart {

class TimestampPool {
public:
    // Throws when the queue family cannot write timestamps.
    explicit TimestampPool(const GpuContext& gpu);

    // Recorded outside the render pass so the pair brackets the whole pass (see docs/platform.md).
    void recordStart(vk::CommandBuffer commands) const;
    void recordEnd(vk::CommandBuffer commands) const;

    // Milliseconds between the last start and end; call after the submission has completed.
    double elapsedMs() const;

private:
    vk::raii::QueryPool pool = nullptr;
    std::uint64_t mask;
    double periodNs;
};

} // namespace hart
