// CSG groups flattened for the GPU: each group's tree as a post-order program of GpuCsgNode
// records (shaders/csg_eval.glsl runs it), every transform composed into its leaves.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"
#include "shaders/gpu_types.h"

namespace hart {

struct CsgProgramRange {
    std::uint32_t first = 0;      // the program's first record in the node array
    std::uint32_t count = 0;      // its records: leaves plus operators
    std::uint32_t leaves = 0;     // primitive evaluations per evaluation of the group
    std::uint32_t cost = 0;       // the leaves' evaluation costs summed, as GpuObject.info.z
};

// Appends the group's program to nodes, in the group's frame. The evaluation order is the one
// csgStackNeed (scene/csg.h) counts, so the reader's check of kCsgStackSize holds here.
CsgProgramRange appendCsgProgram(const SceneObject& group, std::vector<gpu::GpuCsgNode>& nodes);

} // namespace hart
