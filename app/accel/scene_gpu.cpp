#include "accel/scene_gpu.h"

#include <algorithm>
#include <chrono>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include "accel/csg_program.h"
#include "scene/object_transform.h"

namespace hart {
PackedParams packPrimitiveParams(PrimitiveType type, std::span<const float> params) {
    float packed[8] = {};
    for (std::size_t i = 0; i < params.size() && i < 8; ++i) packed[i] = params[i];
    if (type == PrimitiveType::Cone) {
        // The shader takes (sin, cos) of the half angle: no trigonometry per evaluation.
        const float angle = glm::radians(params[0]);
        packed[0] = std::sin(angle);
        packed[1] = std::cos(angle);
        packed[2] = params[1];
    }
    return {glm::vec4(packed[0], packed[1], packed[2], packed[3]), glm::vec4(packed[4], packed[5], packed[6], packed[7])};
}

std::array<glm::vec4, 3> affineRowsOf(const glm::mat3& linear, const glm::vec3& offset) {
    // glm is column-major: linear[c][r].
    return {glm::vec4(linear[0][0], linear[1][0], linear[2][0], offset.x), glm::vec4(linear[0][1], linear[1][1], linear[2][1], offset.y),
            glm::vec4(linear[0][2], linear[1][2], linear[2][2], offset.z)};
}

std::uint32_t primitiveEvaluationCost(PrimitiveType type) {
    return static_cast<std::uint32_t>(std::lround(primitiveInfo(type).evaluationCost * gpu::kEvaluationCostScale));
}

namespace {

// The grids of several groups as one: their cells, programs and words summed, leaves averaged over every cell.
void addPruningStats(CsgPruningStats& total, const CsgPruningStats& grid) {
    const double withPrograms = static_cast<double>(total.cells - total.emptyCells), more = grid.cells - grid.emptyCells;
    total.meanLeaves = withPrograms + more > 0 ? (total.meanLeaves * withPrograms + grid.meanLeaves * more) / (withPrograms + more) : 0.0;
    total.cells += grid.cells;
    total.programs += grid.programs;
    total.emptyCells += grid.emptyCells;
    total.splitCells += grid.splitCells;
    total.words += grid.words;
    total.maxLeaves = std::max(total.maxLeaves, grid.maxLeaves);
    total.fullLeaves = std::max(total.fullLeaves, grid.fullLeaves);
    total.targetCells = std::max(total.targetCells, grid.targetCells);
}

} // namespace

ObjectRecord packObject(const SceneObject& object, const ObjectBound& bound, CsgPruning pruning, const Scene& scene, PackedScene& out) {
    // world -> object: p_obj = R^T (p - t) / s
    const glm::mat3 toObject = glm::transpose(objectRotation(object.rotationDegrees)) / object.scale;
    const glm::vec3 offset = -(toObject * object.position);
    ObjectRecord g;
    g.worldToObject = affineRowsOf(toObject, offset);
    std::uint32_t evaluationCost = 0, evaluations = 1;
    if (object.isGroup()) {
        CsgTree tree;
        const CsgProgramRange program = appendCsgProgram(object, out.csgNodes, pruning == CsgPruning::Grid ? &tree : nullptr);
        const float motionReach = scene.motion.amplitude / object.scale; // in the group's units
        if (scene.motion.moves()) {
            for (std::uint32_t record = program.first; record < program.first + program.count; ++record) {
                const gpu::GpuCsgNode& node = out.csgNodes[record];
                if (node.info.x != gpu::kCsgLeaf) continue;
                out.movingLeaves.push_back({.record = record, .leaf = static_cast<std::uint32_t>(out.movingLeaves.size()), .reach = motionReach,
                                            .rows = {node.toLeaf0, node.toLeaf1, node.toLeaf2}});
            }
        }
        std::uint32_t grid = 0; // its first word plus one; 0: none
        glm::vec4 blendSlots(0.0f);
        if (pruning == CsgPruning::Grid) {
            const auto start = std::chrono::steady_clock::now();
            CsgPruningStats stats;
            const CsgPruningOptions options{
                .targetCells = scene.csgGridCellsOrDefault(), .emptyAbove = 2.0f * scene.march.hitEpsilon / object.scale, .motionReach = motionReach};
            const CsgGridPlacement placement = appendCsgPruningGrid(tree, program, csgPruningRegion(object, motionReach), csgPruningMargin(object),
                                                                    options, out.csgNodes, out.csgCells, &stats);
            out.csgPruningMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            addPruningStats(out.csgPruning, stats);
            grid = placement.firstWord + 1u;
            blendSlots = placement.blendSlots;
        }
        // Record indices as floats, exact below 2^24, which packObjects checks; the grid's word as
        // the float's bits (csg_eval.glsl reads them back with floatBitsToUint, no arithmetic).
        g.params0 = glm::vec4(static_cast<float>(program.first), static_cast<float>(program.count), std::bit_cast<float>(grid), 0.0f);
        g.params1 = blendSlots;
        evaluationCost = program.cost;
        evaluations = program.leaves;
    } else {
        const PackedParams params = packPrimitiveParams(object.type, object.params);
        g.params0 = params.a;
        g.params1 = params.b;
        evaluationCost = primitiveEvaluationCost(object.type);
    }
    g.color = object.color;
    g.scale = object.scale;
    // Both bounds go up whatever the early out: ray culling uses both (an empty bound is all zero).
    g.boundSphere = glm::vec4(bound.sphereCentre, bound.sphereRadius);
    g.boundBoxCentre = 0.5f * (bound.boxMin + bound.boxMax);
    g.boundBoxHalf = 0.5f * (bound.boxMax - bound.boxMin);
    g.type = static_cast<std::uint32_t>(object.type);
    g.boundKind = static_cast<std::uint32_t>(object.bound);
    g.cost = evaluationCost;
    g.evaluations = evaluations;
    return g;
}

namespace {
// The leaf's frame is a translation alone: the rows' 3x3 part is the identity and the scale 1,
// exactly, so the shader may add the translation column in place of applying the rows
// (gpu_types.h, kCsgFramedLeaves).
bool isTranslationOnly(const gpu::GpuCsgNode& leaf) {
    return glm::vec3(leaf.toLeaf0) == glm::vec3(1, 0, 0) && glm::vec3(leaf.toLeaf1) == glm::vec3(0, 1, 0) &&
           glm::vec3(leaf.toLeaf2) == glm::vec3(0, 0, 1) && leaf.color.w == 1.0f;
}
} // namespace

PackedScene packObjects(const Scene& scene, std::span<const ObjectBound> bounds, CsgPruning pruning) {
    if (bounds.size() != scene.objects.size()) throw std::invalid_argument("packObjects: one bound per object expected");
    PackedScene out;
    out.objects.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) out.objects.push_back(packObject(scene.objects[i], bounds[i], pruning, scene, out));
    // Read back from the records, so the set is what the shaders will switch on.
    for (const ObjectRecord& object : out.objects) out.primitiveTypes |= 1u << object.type;
    for (const gpu::GpuCsgNode& node : out.csgNodes) {
        if (node.info.x != gpu::kCsgLeaf) continue;
        out.primitiveTypes |= 1u << node.info.y;
        if (!isTranslationOnly(node)) out.primitiveTypes |= 1u << gpu::kCsgFramedLeaves;
    }
    constexpr std::size_t kExactFloatIndices = std::size_t(1) << 24;
    if (out.csgNodes.size() >= kExactFloatIndices) {
        throw std::runtime_error("the scene's CSG groups need " + std::to_string(out.csgNodes.size()) +
                                 " program records; at most 2^24 - 1 are addressed");
    }
    return out;
}

} // namespace hart
