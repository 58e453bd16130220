// Pruning a CSG group per cell of a grid over its box: for each cell, the smaller program that
// equals the group's tree at every point of the cell, so a march step evaluates only the
// primitives that can decide the distance there (shaders/csg_eval.glsl, csgProgramAt).
//
// In a cell, every node's distance lies in an interval [lo, hi] the host knows without
// evaluating it (a leaf's from its box and balls, a group's from its children's by the operator).
// Folding a group's children left, a child whose interval shows it cannot change the fold is
// dropped: for a union of blend k, lo_i >= H + k, where H bounds the fold so far from above (the
// kernel max(k - |a - b|, 0) is then 0 and the fold is unchanged, to the bit); a child that
// decides it alone (hi_i + k <= L, the fold's lower bound) drops everything before it; the
// intersection and subtraction mirror that. What is left is evaluated in the same order with the
// same operations, so its distance and colour are the tree's, not an approximation of them.
// A cell the tree's interval puts wholly above the hit epsilon is empty: there a march step is
// the interval's lower bound plus the way to the cell's wall, never past a surface, and only the
// steps of a ray through empty space differ from the whole tree's.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/csg_program.h"
#include "scene/primitive_extent.h"
#include "scene/scene.h"
#include "shaders/gpu_types.h"

namespace hart {

struct CsgPruningOptions {
    // Cells of the grid, about, before splitting (the box's longest side gets the most; packObject
    // gives the scene's csgGridCells, or kCsgGridCellsDefault).
    std::uint32_t targetCells = kCsgGridCellsDefault;
    // A cell whose distance is certainly above this everywhere (in the group's units) holds no
    // surface a march can stop at: it gets no program but that lower bound, and a step there goes
    // at least that far past the cell's wall (csg_eval.glsl). Twice the hit epsilon, say.
    float emptyAbove = 0.002f;
    // A cell whose program evaluates more primitives than this is split into kCsgSplit^3 finer
    // cells (once: a grid's cells are not split again).
    std::uint32_t splitAbove = 8;
    // How far each leaf may move from where its record puts it (in the group's units; SceneMotion):
    // every leaf's interval is widened by this, so each cell's program stays the tree's there for
    // any leaves moved that far, and a moving scene rewrites its leaves without pruning again.
    float motionReach = 0.0f;
    // Cells per side of the blocks the build shares among its threads. Each block halves down to
    // its cells, each half pruned over its box from what the half holding it kept, so that a cell
    // (and a split cell's finer cells likewise) prunes from what a box about twice its size kept,
    // not from the whole tree: what a region keeps holds in every region inside it. 1: every cell
    // from the whole tree, and the same programs, in more time (tests compare the two).
    std::uint32_t buildBlock = 8;
};

struct CsgPruningStats {
    std::uint32_t cells = 0;           // cells that were not split, at either level
    std::uint32_t splitCells = 0;      // cells split into finer ones
    std::uint32_t programs = 0;        // distinct cell programs (cells with equal ones share them)
    std::uint32_t emptyCells = 0;      // cells with no surface (no program, a distance bound)
    std::uint32_t words = 0;           // the grid's words in the cell buffer
    double meanLeaves = 0.0;           // primitive evaluations per evaluation, over the cells that have a program
    std::uint32_t maxLeaves = 0;
    std::uint32_t fullLeaves = 0;      // the whole program's
    std::uint32_t targetCells = 0;     // the cells asked for (CsgPruningOptions)
};

// Where appendCsgPruningGrid put a group's grid: its first word in the cell buffer, and the blend
// radii of its operators' slots (gpu_types.h, kCsgWordBlendShift; 0 where unused), which the
// group's params1 carries (ObjectRecord, accel/object_layout.h): the kCsgBlendSlots radii the
// tree's operators apply most, so that most operators of most programs combine with no load of
// their record.
struct CsgGridPlacement {
    std::uint32_t firstWord = 0;
    glm::vec4 blendSlots{0.0f};
};

// Appends the pruning grid of the group whose tree and program range are given to `words` (the
// kBindingCsgCells array; layout in shaders/gpu_types.h) and the operator records its cell
// programs need to `nodes`. region: the grid's box in the group's frame, the group's own box
// grown by margin on every side; outside it the distance to the group's box stands in for the
// tree's (no surface lies nearer).
CsgGridPlacement appendCsgPruningGrid(const CsgTree& tree, const CsgProgramRange& whole, const Aabb& region, float margin,
                                   const CsgPruningOptions& options, std::vector<gpu::GpuCsgNode>& nodes,
                                   std::vector<std::uint32_t>& words, CsgPruningStats* stats = nullptr);

// The box the grid of a group covers: its own box (csgGroupAabb, for leaves that may move up to
// motionReach) and a margin of a tenth of its longest side (csgPruningMargin), where marches slow
// down near the surface.
float csgPruningMargin(const SceneObject& group);
Aabb csgPruningRegion(const SceneObject& group, float motionReach = 0.0f);

} // namespace hart
