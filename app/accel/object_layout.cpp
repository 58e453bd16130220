#include "accel/object_layout.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "scene/primitive_table.h"

namespace hart {

namespace {

constexpr std::uint64_t kVectorBytes = sizeof(glm::vec4);
constexpr std::uint32_t kBoundVectors = 3; // sphere, box centre, box half extents

// Vectors of object data before its params0: the bounds (if any) and the colour.
std::uint32_t vectorsBeforeParams(bool bounds) { return (bounds ? kBoundVectors : 0u) + 1u; }

std::uint32_t paramVectorsIn(const ObjectRecord& object, bool smallStride) { return smallStride ? 2u : objectParamVectors(object.type); }

std::uint32_t dataVectorsOf(const ObjectRecord& object, bool bounds, bool smallStride) {
    return vectorsBeforeParams(bounds) + paramVectorsIn(object, smallStride);
}

static_assert(gpu::kObjectDataSmallParams0 == kBoundVectors + 1 && gpu::kObjectDataSmallStride == gpu::kObjectDataSmallParams0 + 2,
              "a small scene's stride: bounds, colour and two parameter vectors");

bool hasBounds(const ObjectRecord& o) {
    return o.boundKind != gpu::kBoundNone || o.boundSphere != glm::vec4(0.0f) || o.boundBoxCentre != glm::vec3(0.0f) ||
           o.boundBoxHalf != glm::vec3(0.0f);
}

std::uint64_t roundUp(std::uint64_t value, std::uint64_t multiple) { return (value + multiple - 1) / multiple * multiple; }

// The first vector of every chunk's data for chunks of 2^bits objects (bits 0: one chunk), and
// the vectors in all; each chunk ends with an unused vector.
ObjectChunkPlan chunkData(std::span<const ObjectRecord> objects, std::uint32_t bits, bool bounds, bool smallStride, std::uint64_t alignVectors) {
    ObjectChunkPlan plan{.chunkBits = bits, .dataFirst = {}, .dataVectors = 0, .bounds = bounds, .smallStride = smallStride};
    const std::uint64_t perChunk = bits == 0 ? std::max<std::uint64_t>(objects.size(), 1) : std::uint64_t{1} << bits;
    for (std::uint64_t first = 0; first < std::max<std::uint64_t>(objects.size(), 1); first += perChunk) {
        plan.dataVectors = roundUp(plan.dataVectors, alignVectors);
        plan.dataFirst.push_back(plan.dataVectors);
        const std::uint64_t end = std::min<std::uint64_t>(first + perChunk, objects.size());
        for (std::uint64_t i = first; i < end; ++i) plan.dataVectors += dataVectorsOf(objects[i], bounds, smallStride);
        plan.dataVectors += 1; // the unused vector
    }
    return plan;
}

// The largest chunk of vectors the plan gives one descriptor.
std::uint64_t largestChunkVectors(const ObjectChunkPlan& plan) {
    std::uint64_t largest = 0;
    for (std::size_t c = 0; c < plan.dataFirst.size(); ++c) {
        const std::uint64_t end = c + 1 < plan.dataFirst.size() ? plan.dataFirst[c + 1] : plan.dataVectors;
        largest = std::max(largest, end - plan.dataFirst[c]);
    }
    return largest;
}

} // namespace

std::uint32_t objectParamVectors(std::uint32_t type) {
    // packPrimitiveParams packs a primitive's parameters in order, four to a vector (the cone's
    // two as three); a group's are its program, grid and blend slots (packObject).
    if (type == gpu::kPrimCsg) return 2u;
    if (type >= gpu::kPrimCount) throw std::invalid_argument("objectParamVectors: no primitive type " + std::to_string(type));
    return primitiveInfo(static_cast<PrimitiveType>(type)).params.size() > 4 ? 2u : 1u;
}

bool objectsHaveBounds(std::span<const ObjectRecord> objects) {
    return std::any_of(objects.begin(), objects.end(), hasBounds);
}

ObjectChunkPlan planObjectChunks(std::span<const ObjectRecord> objects, std::uint64_t maxRange, std::uint64_t offsetAlignment,
                                 const std::string& what, bool canSplit) {
    const bool smallStride = objects.size() <= gpu::kSmallSceneObjectsMax;
    const bool bounds = smallStride || objectsHaveBounds(objects);
    const std::uint64_t alignment = std::max<std::uint64_t>(offsetAlignment, 1);
    const std::uint64_t alignVectors = std::max<std::uint64_t>(alignment / kVectorBytes, 1);
    ObjectChunkPlan whole = chunkData(objects, 0, bounds, smallStride, alignVectors);
    const std::uint64_t recordBytes = objects.size() * sizeof(gpu::GpuObject), dataBytes = whole.dataVectors * kVectorBytes;
    if (recordBytes <= maxRange && dataBytes <= maxRange) return whole;
    const auto tooLarge = [&](const std::string& why) {
        return std::runtime_error(what + " needs " + std::to_string((recordBytes + dataBytes) >> 20) + " MiB, more than " + why);
    };
    if (!canSplit) {
        throw tooLarge("one binding of this device holds (maxStorageBufferRange " + std::to_string(maxRange >> 20) +
                       " MiB) for its records and one for their data, and it lacks shaderStorageBufferArrayNonUniformIndexing to read several");
    }
    std::uint32_t bits = 0;
    while (bits < 31 && (std::uint64_t{2} << bits) * sizeof(gpu::GpuObject) <= maxRange) ++bits;
    for (; bits > 0; --bits) {
        if (((std::uint64_t{1} << bits) * sizeof(gpu::GpuObject)) % alignment != 0) continue;
        ObjectChunkPlan plan = chunkData(objects, bits, bounds, smallStride, alignVectors);
        if (largestChunkVectors(plan) * kVectorBytes > maxRange) continue;
        if (plan.dataFirst.size() > gpu::kStorageChunksMax) {
            throw tooLarge(std::to_string(gpu::kStorageChunksMax) + " bindings of this device's maxStorageBufferRange of " +
                           std::to_string(maxRange >> 20) + " MiB hold");
        }
        return plan;
    }
    throw tooLarge("one binding of this device holds (maxStorageBufferRange " + std::to_string(maxRange) + " bytes)");
}

void layoutObjectsInto(std::span<const ObjectRecord> objects, const ObjectChunkPlan& plan, std::span<gpu::GpuObject> records,
                       std::span<glm::vec4> data) {
    if (records.size() != objects.size() || data.size() != plan.dataVectors) {
        throw std::invalid_argument("layoutObjectsInto: room for " + std::to_string(records.size()) + " records and " +
                                    std::to_string(data.size()) + " data vectors, where the plan lays out " +
                                    std::to_string(objects.size()) + " and " + std::to_string(plan.dataVectors));
    }
    // Vectors [0, written) are written; the gaps (each chunk's unused vector, the alignment's
    // padding) are zeroed as the next chunk starts and at the end.
    std::uint64_t written = 0;
    const auto zeroUpTo = [&](std::uint64_t end) {
        std::fill(data.begin() + static_cast<std::ptrdiff_t>(written), data.begin() + static_cast<std::ptrdiff_t>(end), glm::vec4(0.0f));
        written = end;
    };
    const auto misplanned = [] { return std::invalid_argument("layoutObjectsInto: the plan was not made for these objects"); };
    std::uint64_t chunk = ~std::uint64_t{0}, first = 0;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const ObjectRecord& o = objects[i];
        const std::uint64_t c = plan.chunkBits == 0 ? 0 : i >> plan.chunkBits;
        if (c != chunk) {
            chunk = c;
            first = plan.dataFirst.at(c);
            if (first < written) throw misplanned();
            zeroUpTo(first);
        }
        if (written + dataVectorsOf(o, plan.bounds, plan.smallStride) > data.size()) throw misplanned();
        if (o.type > gpu::kObjectTypeMask || o.boundKind > gpu::kObjectBoundMask || o.evaluations >= (1u << (32 - gpu::kObjectEvaluationsShift))) {
            throw std::invalid_argument("layoutObjectsInto: object " + std::to_string(i) + "'s type, bound kind or evaluations exceed the record's bits");
        }
        if (!plan.bounds && hasBounds(o)) throw misplanned(); // its bounds would be lost
        if (plan.bounds) {
            data[written++] = o.boundSphere;
            data[written++] = glm::vec4(o.boundBoxCentre, 0.0f);
            data[written++] = glm::vec4(o.boundBoxHalf, 0.0f);
        }
        data[written++] = glm::vec4(o.color, 0.0f);
        const std::uint64_t params = written;
        data[written++] = o.params0;
        if (paramVectorsIn(o, plan.smallStride) > 1) data[written++] = o.params1;
        gpu::GpuObject& record = records[i];
        record.worldToObject0 = o.worldToObject[0];
        record.worldToObject1 = o.worldToObject[1];
        record.worldToObject2 = o.worldToObject[2];
        record.info = glm::uvec4(o.type | o.boundKind << gpu::kObjectBoundShift | o.evaluations << gpu::kObjectEvaluationsShift,
                                 std::bit_cast<std::uint32_t>(o.scale), static_cast<std::uint32_t>(params - first), o.cost);
    }
    zeroUpTo(data.size());
}

ObjectRecord objectRecordAt(std::span<const gpu::GpuObject> records, std::span<const glm::vec4> data, const ObjectChunkPlan& plan,
                            std::size_t i) {
    const gpu::GpuObject& r = records[i];
    const std::uint64_t base = plan.dataFirst.at(plan.chunkBits == 0 ? 0 : i >> plan.chunkBits);
    const std::uint64_t z = base + r.info.z;
    ObjectRecord o;
    o.worldToObject = {r.worldToObject0, r.worldToObject1, r.worldToObject2};
    o.type = r.info.x & gpu::kObjectTypeMask;
    o.boundKind = (r.info.x >> gpu::kObjectBoundShift) & gpu::kObjectBoundMask;
    o.evaluations = r.info.x >> gpu::kObjectEvaluationsShift;
    o.scale = std::bit_cast<float>(r.info.y);
    o.cost = r.info.w;
    o.params0 = data[z];
    if (objectParamVectors(o.type) > 1) o.params1 = data[z + gpu::kObjectDataParams1];
    o.color = glm::vec3(data[z - gpu::kObjectDataColorBefore]);
    if (plan.bounds) {
        o.boundSphere = data[z - gpu::kObjectDataSphereBefore];
        o.boundBoxCentre = glm::vec3(data[z - gpu::kObjectDataBoxCentreBefore]);
        o.boundBoxHalf = glm::vec3(data[z - gpu::kObjectDataBoxHalfBefore]);
    }
    return o;
}

} // namespace hart
