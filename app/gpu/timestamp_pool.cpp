#include "gpu/timestamp_pool.h"

#include <array>
#include <stdexcept>

namespace hart {

TimestampPool::TimestampPool(const GpuContext& gpu)
    : mask(gpu.info.timestampValidBits >= 64 ? ~0ull : (1ull << gpu.info.timestampValidBits) - 1ull),
      periodNs(gpu.info.timestampPeriodNs) {
    if (gpu.info.timestampValidBits == 0) {
        throw std::runtime_error(gpu.info.name + ": its graphics queue has no timestamp support (timestampValidBits = 0)");
    }
    pool = vk::raii::QueryPool(gpu.device, vk::QueryPoolCreateInfo{.queryType = vk::QueryType::eTimestamp, .queryCount = 2});
}

void TimestampPool::recordStart(vk::CommandBuffer commands) const {
    commands.resetQueryPool(*pool, 0, 2);
    commands.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *pool, 0);
}

void TimestampPool::recordEnd(vk::CommandBuffer commands) const {
    commands.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *pool, 1);
}

double TimestampPool::elapsedMs() const {
    const auto [result, ticks] = pool.getResults<std::uint64_t>(0, 2, 2 * sizeof(std::uint64_t), sizeof(std::uint64_t),
                                                                 vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    if (result != vk::Result::eSuccess) throw std::runtime_error("timestamp query results are not available");
    const std::uint64_t elapsed = ((ticks[1] & mask) - (ticks[0] & mask)) & mask;
    return static_cast<double>(elapsed) * periodNs * 1e-6;
}

} // namespace hart
