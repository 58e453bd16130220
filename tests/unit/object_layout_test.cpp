// The objects' compact layout (accel/object_layout.h): every record and its data read back
// exactly, in one descriptor and split over several, with and without bounds; the sizes; how the
// records and data split; the refusals.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "accel/object_layout.h"
#include "accel/scene_gpu.h"
#include "render/storage_chunks.h"
#include "scene/primitive_table.h"

namespace hart {
namespace {

constexpr std::uint64_t kLavapipeRange = 128ull << 20;

// A value of its own for every field of object i, none zero, so a field read from the wrong place shows.
float valueOf(std::size_t i, int field) { return 0.25f + static_cast<float>(i % 1000) * 0.001f + static_cast<float>(field) * 1.5f; }

// Object i: its type cycling through every primitive and a group, each with all its parameters.
ObjectRecord objectNumber(std::size_t i, bool bounds) {
    ObjectRecord o;
    const auto primitives = allPrimitives();
    const bool group = i % (primitives.size() + 1) == primitives.size();
    for (int r = 0; r < 3; ++r) o.worldToObject[static_cast<std::size_t>(r)] = glm::vec4(valueOf(i, 4 * r), valueOf(i, 4 * r + 1), valueOf(i, 4 * r + 2), valueOf(i, 4 * r + 3));
    if (group) {
        o.type = gpu::kPrimCsg;
        o.params0 = glm::vec4(static_cast<float>(i), 7.0f, std::bit_cast<float>(std::uint32_t(i + 1)), 0.0f);
        o.params1 = glm::vec4(valueOf(i, 20), valueOf(i, 21), valueOf(i, 22), 0.0f);
        o.evaluations = static_cast<std::uint32_t>(i % 5000) + 2; // a group's leaves
    } else {
        const PrimitiveInfo& info = primitives[i % primitives.size()];
        std::vector<float> params;
        for (std::size_t k = 0; k < info.params.size(); ++k) params.push_back(valueOf(i, 12 + static_cast<int>(k)));
        const PackedParams packed = packPrimitiveParams(info.type, params);
        o.type = static_cast<std::uint32_t>(info.type);
        o.params0 = packed.a;
        o.params1 = packed.b;
    }
    o.color = glm::vec3(valueOf(i, 23), valueOf(i, 24), valueOf(i, 25));
    o.scale = valueOf(i, 26);
    o.cost = static_cast<std::uint32_t>(i * 37 % 100000);
    if (bounds) {
        o.boundKind = static_cast<std::uint32_t>(i % 3);
        o.boundSphere = glm::vec4(valueOf(i, 27), valueOf(i, 28), valueOf(i, 29), valueOf(i, 30));
        o.boundBoxCentre = glm::vec3(valueOf(i, 31), valueOf(i, 32), valueOf(i, 33));
        o.boundBoxHalf = glm::vec3(valueOf(i, 34), valueOf(i, 35), valueOf(i, 36));
    }
    return o;
}

// The objects laid out into vectors of their own.
struct ObjectLayout {
    std::vector<gpu::GpuObject> records;
    std::vector<glm::vec4> data;
};

ObjectLayout layoutObjects(std::span<const ObjectRecord> objects, const ObjectChunkPlan& plan) {
    ObjectLayout out{.records = std::vector<gpu::GpuObject>(objects.size()), .data = std::vector<glm::vec4>(plan.dataVectors)};
    layoutObjectsInto(objects, plan, out.records, out.data);
    return out;
}

std::vector<ObjectRecord> objectsNumbered(std::size_t count, bool bounds) {
    std::vector<ObjectRecord> objects;
    for (std::size_t i = 0; i < count; ++i) objects.push_back(objectNumber(i, bounds));
    return objects;
}

TEST(ObjectLayoutTest, AParameterVectorLeftOutIsAllZero) {
    // objectParamVectors may leave params1 out only where packPrimitiveParams leaves it zero.
    for (const PrimitiveInfo& info : allPrimitives()) {
        const std::vector<float> params(info.params.size(), 3.0f);
        const PackedParams packed = packPrimitiveParams(info.type, params);
        if (objectParamVectors(static_cast<std::uint32_t>(info.type)) == 1) EXPECT_EQ(packed.b, glm::vec4(0.0f)) << info.name;
        else EXPECT_NE(packed.b, glm::vec4(0.0f)) << info.name;
    }
    EXPECT_EQ(objectParamVectors(gpu::kPrimCsg), 2u);
}

TEST(ObjectLayoutTest, EveryObjectReadsBackExactly) {
    struct Limits {
        std::uint64_t range, alignment;
        bool split;
    };
    for (const bool bounds : {false, true}) {
        // Whole, then split within 4 KiB a descriptor, each chunk at a multiple of 64 bytes: 64
        // objects a chunk (records 4 KiB) or, with bounds, 32 (their data over 4 KiB at 64).
        for (const Limits limits : {Limits{1u << 30, 16, false}, Limits{4096, 64, true}}) {
            SCOPED_TRACE(std::string(bounds ? "with" : "without") + " bounds, range " + std::to_string(limits.range));
            const std::vector<ObjectRecord> objects = objectsNumbered(200, bounds);
            const ObjectChunkPlan plan = planObjectChunks(objects, limits.range, limits.alignment, "objects");
            EXPECT_EQ(plan.bounds, bounds);
            EXPECT_EQ(plan.chunkBits, !limits.split ? 0u : bounds ? 5u : 6u);
            EXPECT_EQ(plan.dataFirst.size(), !limits.split ? 1u : bounds ? 7u : 4u);
            for (const std::uint64_t first : plan.dataFirst) EXPECT_EQ(first * sizeof(glm::vec4) % limits.alignment, 0u);
            const ObjectLayout layout = layoutObjects(objects, plan);
            ASSERT_EQ(layout.records.size(), objects.size());
            ASSERT_EQ(layout.data.size(), plan.dataVectors);
            for (std::size_t i = 0; i < objects.size(); ++i) {
                ASSERT_EQ(objectRecordAt(layout.records, layout.data, plan, i), objects[i]) << "object " << i << ", type " << objects[i].type;
            }
        }
    }
}

TEST(ObjectLayoutTest, InPlaceItWritesEveryVectorAndRefusesTheWrongRoom) {
    // The upload lays out straight into mapped memory, which holds whatever it held: every byte,
    // the gaps between chunks among them, must be what a layout into zeroed vectors gives.
    const std::vector<ObjectRecord> objects = objectsNumbered(200, true);
    const ObjectChunkPlan plan = planObjectChunks(objects, 4096, 64, "objects");
    ASSERT_GT(plan.dataFirst.size(), 1u);
    const ObjectLayout expected = layoutObjects(objects, plan);
    std::vector<gpu::GpuObject> records(objects.size());
    std::vector<glm::vec4> data(plan.dataVectors, glm::vec4(std::bit_cast<float>(0x7fc0dead)));
    std::memset(records.data(), 0xAB, records.size() * sizeof(gpu::GpuObject));
    layoutObjectsInto(objects, plan, records, data);
    EXPECT_EQ(std::memcmp(records.data(), expected.records.data(), records.size() * sizeof(gpu::GpuObject)), 0);
    EXPECT_EQ(std::memcmp(data.data(), expected.data.data(), data.size() * sizeof(glm::vec4)), 0);
    for (std::size_t c = 1; c < plan.dataFirst.size(); ++c) EXPECT_EQ(expected.data[plan.dataFirst[c] - 1], glm::vec4(0.0f)) << "chunk " << c;
    std::vector<glm::vec4> shortData(plan.dataVectors - 1);
    EXPECT_THROW(layoutObjectsInto(objects, plan, records, shortData), std::invalid_argument);
    std::vector<gpu::GpuObject> fewerRecords(objects.size() - 1);
    EXPECT_THROW(layoutObjectsInto(objects, plan, fewerRecords, data), std::invalid_argument);
    // A plan made for objects without bounds has no room for these objects' bounds.
    const ObjectChunkPlan unbounded = planObjectChunks(objectsNumbered(200, false), 4096, 64, "objects");
    std::vector<glm::vec4> unboundedData(unbounded.dataVectors);
    EXPECT_THROW(layoutObjectsInto(objects, unbounded, records, unboundedData), std::invalid_argument);
}

TEST(ObjectLayoutTest, ARecordIs64BytesAndTheDataWhatTheTypeNeeds) {
    static_assert(sizeof(gpu::GpuObject) == 64);
    ObjectRecord sphere;
    sphere.type = gpu::kPrimSphere;
    sphere.params0 = glm::vec4(0.5f, 0.0f, 0.0f, 0.0f);
    const std::vector<ObjectRecord> spheres(1000, sphere);
    // Colour and parameters: 96 bytes a sphere in all, where the record was 160 bytes.
    EXPECT_EQ(planObjectChunks(spheres, kLavapipeRange, 16, "spheres").dataVectors, 1000u * 2 + 1);
    std::vector<ObjectRecord> bounded = spheres;
    bounded[500].boundKind = gpu::kBoundSphere;
    // Bounds for one are bounds for all: 144 bytes a sphere.
    EXPECT_EQ(planObjectChunks(bounded, kLavapipeRange, 16, "spheres").dataVectors, 1000u * 5 + 1);
    ObjectRecord bevel = sphere;
    bevel.type = gpu::kPrimBevelBox;
    EXPECT_EQ(planObjectChunks(std::vector<ObjectRecord>(10, bevel), kLavapipeRange, 16, "bevel boxes").dataVectors, 10u * 3 + 1);
}

TEST(ObjectLayoutTest, ASmallScenesDataLiesAtConstantPlaces) {
    // The pipelines of a scene of kSmallSceneObjectsMax objects or fewer find object i's params0
    // at i * kObjectDataSmallStride + kObjectDataSmallParams0 (scene_storage.glsl, objectDataAt).
    for (std::size_t count = 1; count <= gpu::kSmallSceneObjectsMax + 1; ++count) {
        std::vector<ObjectRecord> objects;
        for (std::size_t i = 0; i < count; ++i) objects.push_back(objectNumber(i * 3, false)); // sphere, capped cylinder, ...
        const ObjectChunkPlan plan = planObjectChunks(objects, kLavapipeRange, 16, "objects");
        EXPECT_EQ(plan.smallStride, count <= gpu::kSmallSceneObjectsMax);
        const ObjectLayout layout = layoutObjects(objects, plan);
        for (std::size_t i = 0; i < count; ++i) {
            EXPECT_EQ(objectRecordAt(layout.records, layout.data, plan, i), objects[i]);
            if (plan.smallStride) {
                EXPECT_EQ(layout.records[i].info.z, i * gpu::kObjectDataSmallStride + gpu::kObjectDataSmallParams0);
            }
        }
    }
}

TEST(ObjectLayoutTest, TheFormatsTwoMillionObjectsFitLavapipe) {
    ObjectRecord sphere;
    sphere.type = gpu::kPrimSphere;
    sphere.boundKind = gpu::kBoundSphere;
    const std::vector<ObjectRecord> spheres(2'000'000, sphere);
    const ObjectChunkPlan plan = planObjectChunks(spheres, kLavapipeRange, 16, "the object buffers (2000000 objects)");
    // 2^21 records of 64 bytes would fit one binding, but not their 80 bytes of data each: 2^20 a chunk.
    EXPECT_EQ(plan.chunkBits, 20u);
    ASSERT_EQ(plan.dataFirst.size(), 2u);
    EXPECT_EQ(plan.dataFirst[1], (1u << 20) * 5 + 1);
    EXPECT_EQ(plan.dataVectors, 2'000'000u * 5 + 2);
    const StorageChunks records = objectRecordChunks(plan, spheres.size());
    EXPECT_EQ(records.bits, 20u);
    EXPECT_EQ(records.count, 2u);
    EXPECT_EQ(records.chunkBytes, (1u << 20) * sizeof(gpu::GpuObject));
}

TEST(ObjectLayoutTest, MoreThanTheBindingsHoldIsRefusedNamingTheLimit) {
    ObjectRecord sphere;
    sphere.type = gpu::kPrimSphere;
    constexpr std::uint64_t kRange = 1u << 20; // 2^14 records a chunk, so 8 chunks hold 131 072 objects
    try {
        planObjectChunks(std::vector<ObjectRecord>(150'000, sphere), kRange, 16, "the object buffers (150000 objects)");
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "the object buffers (150000 objects) needs 13 MiB, more than 8 bindings of this device's "
                                         "maxStorageBufferRange of 1 MiB hold");
    }
    try {
        planObjectChunks(std::vector<ObjectRecord>(30'000, sphere), kRange, 16, "the object buffers (30000 objects)", false);
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "the object buffers (30000 objects) needs 2 MiB, more than one binding of this device holds "
                                         "(maxStorageBufferRange 1 MiB) for its records and one for their data, and it lacks "
                                         "shaderStorageBufferArrayNonUniformIndexing to read several");
    }
    // A device that cannot index descriptor arrays per lane still gets objects that fit one binding.
    EXPECT_EQ(planObjectChunks(std::vector<ObjectRecord>(100, sphere), 16000, 16, "objects", false).dataFirst.size(), 1u);
}

TEST(ObjectLayoutTest, DataDescriptorsCoverEachChunkAndRepeatTheFirst) {
    const std::vector<ObjectRecord> objects = objectsNumbered(200, true);
    const ObjectChunkPlan plan = planObjectChunks(objects, 8192, 64, "objects");
    GpuBuffer buffer; // no Vulkan handle needed: the descriptors only carry offsets and ranges
    buffer.size = plan.dataVectors * sizeof(glm::vec4);
    const auto infos = objectDataDescriptors(buffer, plan);
    const std::size_t count = plan.dataFirst.size();
    for (std::size_t c = 0; c < count; ++c) {
        const std::uint64_t end = c + 1 < count ? plan.dataFirst[c + 1] : plan.dataVectors;
        EXPECT_EQ(infos[c].offset, plan.dataFirst[c] * sizeof(glm::vec4));
        EXPECT_EQ(infos[c].range, (end - plan.dataFirst[c]) * sizeof(glm::vec4));
        EXPECT_LE(infos[c].range, 8192u);
    }
    EXPECT_EQ(infos[count].offset, 0u);
    EXPECT_EQ(infos[count].range, infos[0].range);
    const auto whole = objectDataDescriptors(buffer, planObjectChunks(objects, 1u << 20, 64, "objects"));
    for (const vk::DescriptorBufferInfo& info : whole) EXPECT_EQ(info.range, VK_WHOLE_SIZE);
}

} // namespace
} // namespace hart
