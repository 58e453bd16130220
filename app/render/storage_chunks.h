// A buffer of fixed-size records seen through several storage-buffer descriptors, so that it may
// exceed what one binding can see (maxStorageBufferRange): the scene's objects, their data and BVH
// nodes (shaders/scene_storage.glsl reads them). Chunks hold a power of two of records each, so a
// shader finds record i's chunk with a shift; the data of a chunk's objects is the data buffer's
// chunk of the same number (accel/object_layout.h plans both).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "accel/object_layout.h"
#include "gpu/gpu_buffer.h"
#include "shaders/gpu_types.h"

namespace hart {

struct StorageChunks {
    std::uint32_t bits = 0;   // log2 of the records per chunk; 0: one descriptor sees the whole buffer
    std::uint32_t count = 1;  // chunks in use
    std::uint64_t chunkBytes = 0; // bytes per chunk (the whole buffer when bits is 0)
};

// How to split `records` records of `recordBytes` bytes: one chunk where they fit maxRange, else
// the largest power of two of records per chunk that fits maxRange and starts every chunk at a
// multiple of offsetAlignment (minStorageBufferOffsetAlignment). Throws std::runtime_error naming
// `what`, its size and the limit when kStorageChunksMax chunks cannot hold them, or when they need
// several and the device cannot index descriptor arrays per lane (canSplit false).
StorageChunks planStorageChunks(std::uint64_t records, std::uint64_t recordBytes, std::uint64_t maxRange, std::uint64_t offsetAlignment,
                                const std::string& what, bool canSplit = true);

// The kStorageChunksMax descriptors of the buffer split as `chunks` (the unused ones repeat the
// first, since every descriptor of the binding must be valid).
std::array<vk::DescriptorBufferInfo, gpu::kStorageChunksMax> chunkDescriptors(const GpuBuffer& buffer, const StorageChunks& chunks);

// The records' chunks of `records` objects split as planned.
StorageChunks objectRecordChunks(const ObjectChunkPlan& plan, std::uint64_t records);

// The kStorageChunksMax descriptors of the object data buffer split as planned, chunk c from the
// plan's dataFirst[c] to the next chunk's (the unused ones repeat the first).
std::array<vk::DescriptorBufferInfo, gpu::kStorageChunksMax> objectDataDescriptors(const GpuBuffer& buffer, const ObjectChunkPlan& plan);

// The build of a shader that reads the scene's storage as it is split: `whole` where neither
// buffer is split, else `split` (the HART_SPLIT_STORAGE build, shaders/scene_storage.glsl).
std::span<const std::uint32_t> storageBuild(std::uint32_t objectChunkBits, std::uint32_t bvhNodeChunkBits, std::span<const std::uint32_t> whole,
                                            std::span<const std::uint32_t> split);

} // namespace hart
