#include "accel/csg_pruning.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>

#include "accel/object_bounds.h"
#include "scene/csg.h"

namespace hart {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Where a node's distance lies over a cell, in the group's units.
struct Interval {
    float lo = -kInfinity;
    float hi = kInfinity;
};

// What bounds a leaf's distance without evaluating it, in the group's frame and units.
struct LeafExtent {
    bool bounded = false; // an analytic primitive: never below the distance to its box, never above that to its surface
    Aabb box{};           // holds the surface
    glm::vec3 centre{0.0f}; // the primitive's origin
    float outer = 0.0f;   // a ball about centre holding the surface
    float inner = -1.0f;  // a ball about centre inside the solid; < 0: none known
    float depth = 0.0f;   // no point of the solid lies deeper than this (half the box's smallest side)
};

float boxGap(const Aabb& a, const Aabb& b) {
    return glm::length(glm::max(glm::vec3(0.0f), glm::max(a.min - b.max, b.min - a.max)));
}
float boxFarthest(const Aabb& a, const Aabb& b) { return glm::length(glm::max(glm::abs(a.max - b.min), glm::abs(b.max - a.min))); }
float pointFarthest(const Aabb& a, const glm::vec3& p) { return glm::length(glm::max(glm::abs(a.min - p), glm::abs(a.max - p))); }

LeafExtent leafExtent(const CsgTreeNode& leaf) {
    LeafExtent e;
    const SceneObject& object = *leaf.object;
    // The bevel box is a bound, not exact, yet never below the distance to its box: its section's
    // distance is the exact one of a rounded rectangle inside its rectangle, and offsetting it by
    // the cap rounding e, then subtracting e again, only adds (|(a + e, t + e)| - e >= |(a, t)|).
    e.bounded = hasAnalyticBound(object.type);
    if (!e.bounded) return e;
    const Aabb local = primitiveObjectAabb(object.type, object.params);
    const glm::mat3 toGroup = glm::inverse(leaf.toLeaf);
    e.box = {glm::vec3(kInfinity), glm::vec3(-kInfinity)};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? local.max.x : local.min.x, (corner & 2) ? local.max.y : local.min.y,
                          (corner & 4) ? local.max.z : local.min.z);
        const glm::vec3 q = toGroup * (p - leaf.offset);
        e.box = {glm::min(e.box.min, q), glm::max(e.box.max, q)};
    }
    e.centre = toGroup * (-leaf.offset);
    e.outer = primitiveBoundingRadius(object.type, object.params) * leaf.scale;
    if (const std::optional<float> inner = primitiveInnerRadius(object.type, object.params)) e.inner = *inner * leaf.scale;
    const glm::vec3 half = 0.5f * (local.max - local.min);
    e.depth = std::min({half.x, half.y, half.z}) * leaf.scale;
    return e;
}

Interval leafInterval(const LeafExtent& e, const Aabb& cell) {
    if (!e.bounded) return {};
    const float gap = boxGap(cell, e.box);
    const float toCentre = pointFarthest(cell, e.centre);
    float hi = std::min(boxFarthest(cell, e.box), toCentre + e.outer);
    if (e.inner >= 0.0f) hi = std::min(hi, std::max(toCentre - e.inner, 0.0f));
    return {gap > 0.0f ? gap : -e.depth, hi};
}

// A cell's outcome: a program (record indices, its leaves and their cost), or empty (no records,
// the tree's lower bound lo), or split into a finer grid of such cells.
struct CellProgram {
    std::vector<std::uint32_t> records;
    std::uint32_t leaves = 0, cost = 0;
    float lo = 0.0f;
    std::vector<CellProgram> split; // kCsgSplit^3 cells, x fastest, when split
};

// One thread's pruning of cells: scratch per tree node, reused from cell to cell.
class Pruner {
public:
    Pruner(const CsgTree& tree, std::span<const LeafExtent> leaves, std::span<const std::array<std::uint32_t, 2>> operators,
           std::span<const gpu::GpuCsgNode> nodes, float slack, float emptyAbove, float motionReach)
        : tree_(tree), leaves_(leaves), operators_(operators), nodes_(nodes), slack_(slack), emptyAbove_(emptyAbove), motionReach_(motionReach),
          kept_(tree.nodes.size()), need_(tree.nodes.size(), 1) {}

    // The cell's outcome; a cell whose program evaluates more than splitAbove primitives is split
    // into kCsgSplit^3 cells, each pruned from its program (which equals the tree all over it).
    void pruneCell(const Aabb& cell, std::uint32_t splitAbove, CellProgram& out) {
        candidates_ = nullptr;
        prunedInto(cell, out);
        if (out.records.empty() || out.leaves <= splitAbove) return;
        const std::vector<std::vector<std::uint32_t>> parent = kept_;
        candidates_ = &parent;
        const glm::vec3 size = (cell.max - cell.min) / static_cast<float>(gpu::kCsgSplit);
        out.split.resize(std::size_t(gpu::kCsgSplit) * gpu::kCsgSplit * gpu::kCsgSplit);
        for (std::uint32_t i = 0; i < out.split.size(); ++i) {
            const glm::uvec3 c(i % gpu::kCsgSplit, (i / gpu::kCsgSplit) % gpu::kCsgSplit, i / (gpu::kCsgSplit * gpu::kCsgSplit));
            const glm::vec3 lo = cell.min + size * glm::vec3(c);
            // The outer walls are the cell's own, so that the finer cells cover it exactly.
            const glm::vec3 hi = glm::mix(lo + size, cell.max, glm::vec3(glm::equal(c, glm::uvec3(gpu::kCsgSplit - 1))));
            prunedInto({lo, hi}, out.split[i]);
        }
        candidates_ = nullptr;
        out.records.clear();
    }

private:
    const CsgTree& tree_;
    std::span<const LeafExtent> leaves_;
    std::span<const std::array<std::uint32_t, 2>> operators_; // per group node: its operator record, unswapped and swapped
    std::span<const gpu::GpuCsgNode> nodes_;
    float slack_; // margin for the device's rounding against the host's
    float emptyAbove_;
    float motionReach_; // a leaf moved this far changes its distance by at most as much
    const std::vector<std::vector<std::uint32_t>>* candidates_ = nullptr; // per group node: the children to try; null: all
    std::vector<std::vector<std::uint32_t>> kept_; // per group node: the children left, in order
    std::vector<std::size_t> need_;                // per node: its pruned program's stack
    std::vector<std::size_t> needs_;               // scratch

    void prunedInto(const Aabb& cell, CellProgram& out) {
        out.records.clear();
        out.leaves = out.cost = 0;
        const Interval tree = prune(0, cell);
        out.lo = tree.lo;
        if (!(tree.lo > emptyAbove_)) emit(0, out.records, out.leaves, out.cost);
    }

    Interval prune(std::uint32_t index, const Aabb& cell) {
        const CsgTreeNode& node = tree_.nodes[index];
        if (node.childCount == 0) {
            need_[index] = 1;
            const Interval still = leafInterval(leaves_[index], cell);
            return {still.lo - motionReach_, still.hi + motionReach_};
        }
        const CsgOperator op = node.object->csgOperator;
        const float k = node.blend, margin = node.blend + slack_;
        std::vector<std::uint32_t>& kept = kept_[index];
        kept.clear();
        // The fold so far lies within [acc.lo, acc.hi]: the hard operator's bounds (the children's
        // smallest lo and hi for a union), moved by the most a smooth fold of that many children
        // moves it (csgUnionLowering; the intersection and subtraction mirror the union).
        Interval hard, acc;
        const std::vector<std::uint32_t>* candidates = candidates_ ? &(*candidates_)[index] : nullptr;
        const std::size_t count = candidates ? candidates->size() : node.childCount;
        for (std::size_t j = 0; j < count; ++j) {
            const std::uint32_t i = candidates ? (*candidates)[j] : static_cast<std::uint32_t>(j);
            Interval c = prune(node.firstChild + i, cell);
            if (op == CsgOperator::Subtraction && i > 0) c = {-c.hi, -c.lo}; // the fold takes the maximum with -c
            if (j == 0) {
                kept.push_back(i);
                hard = acc = c;
                continue;
            }
            if (op == CsgOperator::Union) {
                if (c.lo >= acc.hi + margin) continue;       // at least k above the fold: the fold is unchanged
                if (c.hi + margin <= acc.lo) {               // at least k below it: the fold becomes this child
                    kept.assign(1, i);
                    hard = acc = c;
                    continue;
                }
                kept.push_back(i);
                hard = {std::min(hard.lo, c.lo), std::min(hard.hi, c.hi)};
                acc = {hard.lo - csgUnionLowering(k, kept.size()), hard.hi};
                continue;
            }
            if (c.hi <= acc.lo - margin) continue;
            if (op == CsgOperator::Intersection && c.lo - margin >= acc.hi) {
                kept.assign(1, i);
                hard = acc = c;
                continue;
            }
            kept.push_back(i);
            hard = {std::max(hard.lo, c.lo), std::max(hard.hi, c.hi)};
            acc = {hard.lo, hard.hi + csgUnionLowering(k, kept.size())};
        }
        if (kept.size() == 1) {
            need_[index] = need_[node.firstChild + kept[0]];
        } else {
            needs_.clear();
            for (std::uint32_t i : kept) needs_.push_back(need_[node.firstChild + i]);
            need_[index] = csgFoldStackNeed(needs_);
        }
        return acc;
    }

    void emit(std::uint32_t index, std::vector<std::uint32_t>& program, std::uint32_t& leaves, std::uint32_t& cost) {
        const CsgTreeNode& node = tree_.nodes[index];
        if (node.childCount == 0) {
            program.push_back(csgProgramWord(node.record, nodes_[node.record]));
            ++leaves;
            cost += nodes_[node.record].info.z;
            return;
        }
        const std::vector<std::uint32_t>& kept = kept_[index];
        if (kept.size() == 1) {
            emit(node.firstChild + kept[0], program, leaves, cost);
            return;
        }
        const bool swap = csgSwapsFirstTwo(std::array{need_[node.firstChild + kept[0]], need_[node.firstChild + kept[1]]});
        emit(node.firstChild + kept[swap ? 1 : 0], program, leaves, cost);
        for (std::size_t j = 1; j < kept.size(); ++j) {
            emit(node.firstChild + kept[j == 1 ? (swap ? 0 : 1) : j], program, leaves, cost);
            const std::uint32_t record = operators_[index][j == 1 && swap ? 1 : 0];
            program.push_back(csgProgramWord(record, nodes_[record]));
        }
    }
};

std::uint32_t floatWord(float value) { return std::bit_cast<std::uint32_t>(value); }

// Grids and their cells into the word array (layout in shaders/gpu_types.h), equal programs once.
class GridWriter {
public:
    explicit GridWriter(std::vector<std::uint32_t>& words) : words_(words) {}
    CsgPruningStats stats;

    // Returns the grid's first word.
    std::uint32_t write(const glm::vec3& origin, const glm::vec3& cellSize, const glm::uvec3& dims, std::span<const CellProgram> cells,
                        float margin = 0.0f) {
        const std::size_t base = words_.size();
        words_.insert(words_.end(), {floatWord(origin.x), floatWord(origin.y), floatWord(origin.z), floatWord(1.0f / cellSize.x),
                                     floatWord(1.0f / cellSize.y), floatWord(1.0f / cellSize.z), dims.x, dims.y, dims.z,
                                     floatWord(margin)});
        const std::size_t table = words_.size();
        words_.resize(table + cells.size() * gpu::kCsgCellWords);
        for (std::size_t cell = 0; cell < cells.size(); ++cell) {
            const CellProgram& p = cells[cell];
            std::array<std::uint32_t, gpu::kCsgCellWords> entry{};
            if (!p.split.empty()) {
                const glm::uvec3 c(cell % dims.x, (cell / dims.x) % dims.y, cell / (std::size_t(dims.x) * dims.y));
                const glm::vec3 lo = origin + cellSize * glm::vec3(c);
                entry = {write(lo, cellSize / static_cast<float>(gpu::kCsgSplit), glm::uvec3(gpu::kCsgSplit), p.split), gpu::kCsgSplitCell, 0u, 0u};
                ++stats.splitCells;
            } else if (p.records.empty()) { // an empty cell: its distance bound where the program would start
                entry = {floatWord(p.lo), 0u, 0u, 0u};
                ++stats.cells;
                ++stats.emptyCells;
            } else {
                const std::string key(reinterpret_cast<const char*>(p.records.data()), p.records.size() * sizeof(std::uint32_t));
                auto [it, added] = shared_.try_emplace(key, static_cast<std::uint32_t>(words_.size()));
                if (added) words_.insert(words_.end(), p.records.begin(), p.records.end());
                entry = {it->second, static_cast<std::uint32_t>(p.records.size()), p.leaves, p.cost};
                ++stats.cells;
                stats.programs = static_cast<std::uint32_t>(shared_.size());
                const double withPrograms = stats.cells - stats.emptyCells;
                stats.meanLeaves += (p.leaves - stats.meanLeaves) / withPrograms;
                stats.maxLeaves = std::max(stats.maxLeaves, p.leaves);
            }
            std::copy(entry.begin(), entry.end(), words_.begin() + static_cast<std::ptrdiff_t>(table + cell * gpu::kCsgCellWords));
        }
        if (words_.size() >= (std::size_t(1) << 31)) throw std::runtime_error("the CSG pruning grids need more than 2^31 words");
        return static_cast<std::uint32_t>(base);
    }

private:
    std::vector<std::uint32_t>& words_;
    std::unordered_map<std::string, std::uint32_t> shared_; // a program's records as bytes -> its first word
};

} // namespace

float csgPruningMargin(const SceneObject& group) {
    const Aabb box = csgGroupAabb(group);
    const glm::vec3 extent = box.max - box.min;
    return std::max(0.1f * std::max({extent.x, extent.y, extent.z}), 1e-6f);
}

Aabb csgPruningRegion(const SceneObject& group, float motionReach) {
    const Aabb box = csgGroupAabb(group, motionReach);
    const float margin = csgPruningMargin(group);
    return {box.min - margin, box.max + margin};
}

std::uint32_t appendCsgPruningGrid(const CsgTree& tree, const CsgProgramRange& whole, const Aabb& region, float margin,
                                   const CsgPruningOptions& options, std::vector<gpu::GpuCsgNode>& nodes,
                                   std::vector<std::uint32_t>& words, CsgPruningStats* stats) {
    if (tree.nodes.empty() || tree.nodes[0].childCount == 0) throw std::invalid_argument("appendCsgPruningGrid: a group's tree expected");
    const glm::vec3 extent = glm::max(region.max - region.min, glm::vec3(1e-6f));
    if (!std::isfinite(extent.x + extent.y + extent.z)) throw std::invalid_argument("appendCsgPruningGrid: the region must be finite");

    // Cells about as wide in every direction, targetCells of them.
    const float side = std::cbrt(extent.x * extent.y * extent.z / static_cast<float>(std::max(options.targetCells, 1u)));
    const glm::uvec3 dims = glm::clamp(glm::uvec3(glm::ceil(extent / side)), glm::uvec3(1u), glm::uvec3(256u));
    const glm::vec3 cellSize = extent / glm::vec3(dims);
    const std::uint32_t cellCount = dims.x * dims.y * dims.z;

    std::vector<LeafExtent> leaves(tree.nodes.size());
    std::vector<std::array<std::uint32_t, 2>> operators(tree.nodes.size());
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const CsgTreeNode& node = tree.nodes[i];
        if (node.childCount == 0) {
            leaves[i] = leafExtent(node);
            continue;
        }
        for (std::size_t swap = 0; swap < 2; ++swap) {
            operators[i][swap] = static_cast<std::uint32_t>(nodes.size());
            nodes.push_back(csgOperatorRecord(node.object->csgOperator, node.blend, swap == 1));
        }
    }
    const float slack = 1e-4f * glm::length(extent);

    // Every cell's program, the z slices shared among the threads.
    std::vector<CellProgram> programs(cellCount);
    const unsigned threadCount = std::clamp(std::thread::hardware_concurrency(), 1u, std::min(dims.z, 16u));
    {
        std::vector<std::jthread> threads;
        for (unsigned t = 0; t < threadCount; ++t) {
            threads.emplace_back([&, t] {
                Pruner pruner(tree, leaves, operators, nodes, slack, options.emptyAbove, options.motionReach);
                for (std::uint32_t z = t; z < dims.z; z += threadCount) {
                    for (std::uint32_t y = 0; y < dims.y; ++y) {
                        for (std::uint32_t x = 0; x < dims.x; ++x) {
                            const glm::vec3 lo = region.min + cellSize * glm::vec3(x, y, z);
                            pruner.pruneCell({lo, lo + cellSize}, options.splitAbove, programs[x + dims.x * (y + dims.y * z)]);
                        }
                    }
                }
            });
        }
    }

    const std::uint32_t base = static_cast<std::uint32_t>(words.size());
    GridWriter writer(words);
    writer.write(region.min, cellSize, dims, programs, margin);
    if (stats) {
        *stats = writer.stats;
        stats->fullLeaves = whole.leaves;
        stats->words = static_cast<std::uint32_t>(std::min<std::size_t>(words.size() - base, std::numeric_limits<std::uint32_t>::max()));
    }
    if (words.size() > std::numeric_limits<std::uint32_t>::max()) throw std::runtime_error("the CSG pruning grids need more than 2^32 words");
    return base;
}

} // namespace hart
