#include "render/storage_chunks.h"

#include <algorithm>
#include <stdexcept>

namespace hart {

StorageChunks planStorageChunks(std::uint64_t records, std::uint64_t recordBytes, std::uint64_t maxRange, std::uint64_t offsetAlignment,
                                const std::string& what, bool canSplit) {
    const std::uint64_t bytes = records * recordBytes;
    if (bytes <= maxRange) return StorageChunks{.bits = 0, .count = 1, .chunkBytes = bytes};
    const auto tooLarge = [&](const std::string& why) {
        return std::runtime_error(what + " needs " + std::to_string(bytes >> 20) + " MiB, more than " + why);
    };
    if (!canSplit) {
        throw tooLarge("one binding of this device holds (maxStorageBufferRange " + std::to_string(maxRange >> 20) +
                       " MiB), and it lacks shaderStorageBufferArrayNonUniformIndexing to read several");
    }
    std::uint32_t bits = 0;
    while (bits < 31 && (std::uint64_t{2} << bits) * recordBytes <= maxRange) ++bits;
    const std::uint64_t alignment = std::max<std::uint64_t>(offsetAlignment, 1);
    while (bits > 0 && ((std::uint64_t{1} << bits) * recordBytes) % alignment != 0) --bits;
    if (bits == 0) throw tooLarge("one binding of this device holds (maxStorageBufferRange " + std::to_string(maxRange) + " bytes)");
    const std::uint64_t perChunk = std::uint64_t{1} << bits;
    const std::uint64_t count = (records + perChunk - 1) / perChunk;
    if (count > gpu::kStorageChunksMax) {
        throw tooLarge(std::to_string(gpu::kStorageChunksMax) + " bindings of this device's maxStorageBufferRange of " +
                       std::to_string(maxRange >> 20) + " MiB hold");
    }
    return StorageChunks{.bits = bits, .count = static_cast<std::uint32_t>(count), .chunkBytes = perChunk * recordBytes};
}

std::array<vk::DescriptorBufferInfo, gpu::kStorageChunksMax> chunkDescriptors(const GpuBuffer& buffer, const StorageChunks& chunks) {
    std::array<vk::DescriptorBufferInfo, gpu::kStorageChunksMax> infos;
    for (std::uint32_t c = 0; c < gpu::kStorageChunksMax; ++c) {
        const std::uint32_t chunk = c < chunks.count ? c : 0;
        const vk::DeviceSize offset = chunks.bits == 0 ? 0 : chunk * chunks.chunkBytes;
        const vk::DeviceSize range = chunks.bits == 0 ? VK_WHOLE_SIZE : std::min<vk::DeviceSize>(chunks.chunkBytes, buffer.size - offset);
        infos[c] = vk::DescriptorBufferInfo{.buffer = *buffer.buffer, .offset = offset, .range = range};
    }
    return infos;
}

StorageChunks objectRecordChunks(const ObjectChunkPlan& plan, std::uint64_t records) {
    if (plan.chunkBits == 0) return StorageChunks{.bits = 0, .count = 1, .chunkBytes = records * sizeof(gpu::GpuObject)};
    return StorageChunks{.bits = plan.chunkBits, .count = static_cast<std::uint32_t>(plan.dataFirst.size()),
                         .chunkBytes = (std::uint64_t{1} << plan.chunkBits) * sizeof(gpu::GpuObject)};
}

std::array<vk::DescriptorBufferInfo, gpu::kStorageChunksMax> objectDataDescriptors(const GpuBuffer& buffer, const ObjectChunkPlan& plan) {
    std::array<vk::DescriptorBufferInfo, gpu::kStorageChunksMax> infos;
    const std::size_t count = plan.dataFirst.size();
    for (std::uint32_t c = 0; c < gpu::kStorageChunksMax; ++c) {
        const std::size_t chunk = c < count ? c : 0;
        const std::uint64_t end = chunk + 1 < count ? plan.dataFirst[chunk + 1] : plan.dataVectors;
        const vk::DeviceSize offset = plan.dataFirst[chunk] * sizeof(glm::vec4);
        const vk::DeviceSize range = count == 1 ? VK_WHOLE_SIZE : (end - plan.dataFirst[chunk]) * sizeof(glm::vec4);
        infos[c] = vk::DescriptorBufferInfo{.buffer = *buffer.buffer, .offset = offset, .range = range};
    }
    return infos;
}

std::span<const std::uint32_t> storageBuild(std::uint32_t objectChunkBits, std::uint32_t bvhNodeChunkBits, std::span<const std::uint32_t> whole,
                                            std::span<const std::uint32_t> split) {
    return objectChunkBits == 0 && bvhNodeChunkBits == 0 ? whole : split;
}

} // namespace hart
