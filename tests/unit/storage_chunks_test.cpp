// How a buffer of records (the BVH nodes) is split over descriptors when one binding cannot see
// them all (maxStorageBufferRange): chunk sizes, alignment and the refusal past kStorageChunksMax.
// The objects' records and data split together: object_layout_test.cpp.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "render/storage_chunks.h"

namespace hart {
namespace {

constexpr std::uint64_t kLavapipeRange = 128ull << 20;
constexpr std::uint64_t kRecordBytes = 160; // a record of 160 bytes

TEST(StorageChunksTest, ABufferWithinOneBindingIsOneChunk) {
    const StorageChunks c = planStorageChunks(800'000, kRecordBytes, kLavapipeRange, 16, "records");
    EXPECT_EQ(c.bits, 0u);
    EXPECT_EQ(c.count, 1u);
    EXPECT_EQ(c.chunkBytes, 800'000u * kRecordBytes);
    // Exactly the limit still fits.
    EXPECT_EQ(planStorageChunks(kLavapipeRange / 16, 16, kLavapipeRange, 16, "x").count, 1u);
}

TEST(StorageChunksTest, ManyRecordsSplitInPowersOfTwo) {
    const StorageChunks c = planStorageChunks(2'000'000, kRecordBytes, kLavapipeRange, 16, "records");
    EXPECT_EQ(c.bits, 19u); // 2^19 records of 160 bytes: 80 MiB, the largest power of two within 128 MiB
    EXPECT_EQ(c.count, 4u);
    EXPECT_EQ(c.chunkBytes, (1ull << 19) * kRecordBytes);
    EXPECT_LE(c.chunkBytes, kLavapipeRange);
    const StorageChunks nodes = planStorageChunks(4'000'000, sizeof(gpu::GpuBvhNode), kLavapipeRange, 16, "nodes");
    EXPECT_EQ(nodes.bits, 21u); // 2^21 nodes of 48 bytes: 96 MiB
    EXPECT_EQ(nodes.count, 2u);
}

TEST(StorageChunksTest, EveryChunkStartsAtTheOffsetAlignment) {
    // 48-byte records: 2^b * 48 is a multiple of 256 only from b = 4 (768 bytes) on.
    const StorageChunks c = planStorageChunks(100, 48, 1000, 256, "nodes");
    EXPECT_EQ(c.bits, 4u);
    EXPECT_EQ(c.chunkBytes % 256, 0u);
    EXPECT_EQ(c.count, 7u); // ceil(100 / 16)
}

TEST(StorageChunksTest, MoreThanTheBindingsHoldIsRefusedNamingTheLimit) {
    try {
        planStorageChunks(5'000'000, kRecordBytes, kLavapipeRange, 16, "the buffer (5000000 records)");
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "the buffer (5000000 records) needs 762 MiB, more than 8 bindings of this device's "
                                         "maxStorageBufferRange of 128 MiB hold");
    }
    // A range smaller than one record cannot hold a chunk at all.
    EXPECT_THROW(planStorageChunks(10, 160, 100, 16, "records"), std::runtime_error);
    // A device that cannot index descriptor arrays per lane gets one binding, or the refusal.
    EXPECT_EQ(planStorageChunks(100, 160, 16000, 16, "records", false).count, 1u);
    try {
        planStorageChunks(1'000'000, kRecordBytes, kLavapipeRange, 16, "the buffer (1000000 records)", false);
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "the buffer (1000000 records) needs 152 MiB, more than one binding of this device holds "
                                         "(maxStorageBufferRange 128 MiB), and it lacks shaderStorageBufferArrayNonUniformIndexing to read several");
    }
}

TEST(StorageChunksTest, DescriptorsCoverTheBufferAndRepeatTheFirstChunk) {
    GpuBuffer buffer; // no Vulkan handle needed: the descriptors only carry offsets and ranges
    buffer.size = 100 * 48;
    const StorageChunks c = planStorageChunks(100, 48, 1000, 256, "nodes"); // 7 chunks of 16 nodes
    const auto infos = chunkDescriptors(buffer, c);
    for (std::uint32_t i = 0; i < c.count; ++i) {
        EXPECT_EQ(infos[i].offset, i * c.chunkBytes);
        EXPECT_EQ(infos[i].range, std::min<vk::DeviceSize>(c.chunkBytes, buffer.size - i * c.chunkBytes));
    }
    EXPECT_EQ(infos[6].range, 4u * 48); // the last chunk holds the 4 nodes left
    EXPECT_EQ(infos[7].offset, 0u);
    EXPECT_EQ(infos[7].range, c.chunkBytes);
    const auto whole = chunkDescriptors(buffer, planStorageChunks(100, 48, 1u << 20, 256, "nodes"));
    for (const vk::DescriptorBufferInfo& info : whole) EXPECT_EQ(info.range, VK_WHOLE_SIZE);
}

} // namespace
} // namespace hart
