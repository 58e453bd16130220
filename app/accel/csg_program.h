// CSG groups flattened for the GPU: each group's tree as a post-order program of GpuCsgNode
// records (shaders/csg_eval.glsl runs it), every transform composed into its leaves.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shaders/gpu_types.h"

namespace hart {

struct CsgProgramRange {
    std::uint32_t first = 0;      // the program's first record in the node array
    std::uint32_t count = 0;      // its records: leaves plus operators
    std::uint32_t leaves = 0;     // primitive evaluations per evaluation of the group
    std::uint32_t cost = 0;       // the leaves' evaluation costs summed, as ObjectRecord.cost
};

// The group's tree as its program was written, for pruning (accel/csg_pruning.h): nodes[0] is
// the group, each group's children lie together in the scene's order, and everything is in the
// group's frame and units.
struct CsgTreeNode {
    const SceneObject* object = nullptr;
    std::uint32_t firstChild = 0; // a group's children: nodes [firstChild, firstChild + childCount)
    std::uint32_t childCount = 0; // 0 for a leaf
    float blend = 0.0f;           // a group's k, in the group's units (as its operator records)
    std::uint32_t record = 0;     // a leaf's record in the node array
    glm::mat3 toLeaf{1.0f};       // a leaf's frame: p_leaf = toLeaf p + offset
    glm::vec3 offset{0.0f};
    float scale = 1.0f;           // a leaf's distances times scale are the group's
};
struct CsgTree {
    std::vector<CsgTreeNode> nodes;
};

// Appends the group's program to nodes, in the group's frame, and fills tree when given. The
// evaluation order is the one csgStackNeed (scene/csg.h) counts, so the reader's check of
// kCsgStackSize holds here.
CsgProgramRange appendCsgProgram(const SceneObject& group, std::vector<gpu::GpuCsgNode>& nodes, CsgTree* tree = nullptr);

// An operator record: combines the two distances on top of the stack with blend k (in the
// group's units), the right one first when swap; blendSlot: where a pruning grid's program finds
// k without the record (gpu_types.h, kCsgWordBlendShift), 0: in the record.
gpu::GpuCsgNode csgOperatorRecord(CsgOperator op, float blend, bool swap, std::uint32_t blendSlot = 0);

// The word a pruning cell's program holds for record `index` of the node array: the index, with
// the record's operator, stacking and (an operator's) blend slot in the bits above it
// (gpu_types.h, kCsgWord*). index must be below 2^kCsgWordRecordBits (packObjects refuses more
// records).
std::uint32_t csgProgramWord(std::uint32_t index, const gpu::GpuCsgNode& record);

} // namespace hart
