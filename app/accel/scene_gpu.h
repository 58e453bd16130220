// Scene objects packed for the GPU: whole records (accel/object_layout.h lays them out as
// shaders/gpu_types.h says), CSG programs and pruning grids.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "shaders/gpu_types.h"
#include "accel/csg_motion.h"
#include "accel/csg_pruning.h"
#include "accel/object_layout.h"
#include "accel/object_bounds.h"
#include "options/option_values.h"
#include "scene/scene.h"

namespace hart {

struct PackedParams {
    glm::vec4 a; // ObjectRecord.params0
    glm::vec4 b; // ObjectRecord.params1
};

// p -> linear p + offset as the three rows ObjectRecord.worldToObject and GpuCsgNode.toLeaf* hold
// (xyz: a row of linear, w: that row's offset), which shaders/affine.glsl dots with p.
std::array<glm::vec4, 3> affineRowsOf(const glm::mat3& linear, const glm::vec3& offset);

// Scene-file parameters to what shaders/sdf_primitives.glsl primitiveDistance takes.
PackedParams packPrimitiveParams(PrimitiveType type, std::span<const float> params);

// One evaluation of the primitive's SDF in 1/kEvaluationCostScale march steps (ObjectRecord.cost).
std::uint32_t primitiveEvaluationCost(PrimitiveType type);

// The scene's objects, every CSG group's program and, with pruning, every group's pruning grid,
// as the shaders bind them.
struct PackedScene {
    std::vector<ObjectRecord> objects;
    std::vector<gpu::GpuCsgNode> csgNodes; // empty when the scene has no group
    std::vector<std::uint32_t> csgCells;   // the grids' words (kBindingCsgCells); empty without any
    CsgPruningStats csgPruning;            // the grids' cells, programs and words summed; leaves over every group's cells
    double csgPruningMs = 0.0;             // building the grids, on the host
    std::uint32_t primitiveTypes = 0;      // bit kPrim* of every type packed, groups' leaves included, and kCsgFramedLeaves (the trace shader's kPrimitiveTypes)
    std::vector<MovingCsgLeaf> movingLeaves; // every group's leaves, in the scene's order, when the scene moves (SceneMotion)
};

// bound: the object's early-out bound in object space; used when object.bound is not None. A
// group's program is appended to out.csgNodes, and with pruning its grid to out.csgCells, its
// empty cells those above twice the scene's hit epsilon (in world units), pruned for the scene's
// motion; where the scene moves, its leaves go to out.movingLeaves.
ObjectRecord packObject(const SceneObject& object, const ObjectBound& bound, CsgPruning pruning, const Scene& scene, PackedScene& out);
// bounds: one per object, as computeObjectBounds returns them.
PackedScene packObjects(const Scene& scene, std::span<const ObjectBound> bounds, CsgPruning pruning);

} // namespace hart
