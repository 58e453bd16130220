#include "accel/csg_pruning.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <unordered_set>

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

// The interval's two ends apart: a union drops most leaves on the lower one alone.
float leafLower(const LeafExtent& e, const Aabb& cell) {
    if (!e.bounded) return -kInfinity;
    const float gap = boxGap(cell, e.box);
    return gap > 0.0f ? gap : -e.depth;
}
float leafUpper(const LeafExtent& e, const Aabb& cell) {
    if (!e.bounded) return kInfinity;
    const float toCentre = pointFarthest(cell, e.centre);
    float hi = std::min(boxFarthest(cell, e.box), toCentre + e.outer);
    if (e.inner >= 0.0f) hi = std::min(hi, std::max(toCentre - e.inner, 0.0f));
    return hi;
}

// A cell's outcome: a program (record indices, its leaves and their cost), or empty (no records,
// the tree's lower bound lo), or split into a finer grid of such cells. The records lie in the
// words of the thread that pruned the cell (one array a thread: a cell's own would be half a
// million allocations for a fine grid).
struct CellProgram {
    std::uint32_t thread = 0, first = 0, length = 0; // the records: programWords[thread][first, first + length)
    std::uint32_t leaves = 0, cost = 0;
    float lo = 0.0f;
    std::vector<CellProgram> split; // kCsgSplit^3 cells, x fastest, when split
};

// One thread's pruning of cells: scratch per tree node, reused from cell to cell.
class Pruner {
public:
    Pruner(const CsgTree& tree, std::span<const LeafExtent> leaves, std::span<const std::array<std::uint32_t, 2>> operators,
           std::span<const gpu::GpuCsgNode> nodes, float slack, float emptyAbove, float motionReach, bool halve, std::uint32_t thread,
           std::vector<std::uint32_t>& programWords)
        : tree_(tree), leaves_(leaves), operators_(operators), nodes_(nodes), slack_(slack), emptyAbove_(emptyAbove), motionReach_(motionReach),
          halve_(halve), thread_(thread), programWords_(programWords),
          kept_(tree.nodes.size()), need_(tree.nodes.size(), 1), groupSlot_(tree.nodes.size(), 0) {
        for (std::uint32_t i = 0; i < tree.nodes.size(); ++i) {
            if (tree.nodes[i].childCount == 0) continue;
            groupSlot_[i] = static_cast<std::uint32_t>(groups_.size());
            groups_.push_back(i);
        }
    }

    // What a prune kept, to prune regions inside its own from: the children each group node kept,
    // in order (those of groups it did not reach are left over from earlier prunes, never read).
    struct Kept {
        std::vector<std::uint32_t> first;    // per group (groupSlot_), its children's first entry; one more at the end
        std::vector<std::uint32_t> children; // child positions
    };

    // The cells [first, end) of a grid, each one's outcome into out(c), pruned from `from`, what a
    // prune over a box holding them kept (null: the whole tree). What a region keeps holds in every
    // region inside it, so the range halves along every axis, each half of more than one cell
    // prunes its own box from `from` and passes on what it kept: each cell starts from what a box
    // about twice its size kept rather than from the whole tree. cellBox(c) must grow with c (a
    // range's box is its first cell's minimum and its last cell's maximum); a cell whose program
    // evaluates more than splitAbove primitives is split (pruneCell).
    template <class CellBox, class Out>
    void pruneCells(const glm::uvec3& first, const glm::uvec3& end, const CellBox& cellBox, const Out& out, std::uint32_t splitAbove,
                    const Kept* from) {
        if (!halve_) { // each cell from `from` alone
            for (std::uint32_t z = first.z; z < end.z; ++z) {
                for (std::uint32_t y = first.y; y < end.y; ++y) {
                    for (std::uint32_t x = first.x; x < end.x; ++x) pruneCell(cellBox({x, y, z}), splitAbove, from, out({x, y, z}));
                }
            }
            return;
        }
        const glm::uvec3 mid = first + (end - first + 1u) / 2u;
        for (std::uint32_t part = 0; part < 8; ++part) {
            const glm::bvec3 upper((part & 1) != 0, (part & 2) != 0, (part & 4) != 0);
            const glm::uvec3 lo = glm::mix(first, mid, upper), hi = glm::mix(mid, end, upper);
            if (glm::any(glm::greaterThanEqual(lo, hi))) continue; // the upper half of an axis of one cell
            if (glm::all(glm::equal(hi - lo, glm::uvec3(1u)))) {
                pruneCell(cellBox(lo), splitAbove, from, out(lo));
                continue;
            }
            candidates_ = from;
            prune(0, {cellBox(lo).min, cellBox(hi - 1u).max});
            const Kept kept = snapshot();
            pruneCells(lo, hi, cellBox, out, splitAbove, &kept);
        }
    }

private:
    // The cell's outcome, pruned from the children kept over a region holding it (null: the whole
    // tree); a cell whose program evaluates more than splitAbove primitives is split into
    // kCsgSplit^3 cells, each pruned from its program (which equals the tree all over it).
    void pruneCell(const Aabb& cell, std::uint32_t splitAbove, const Kept* from, CellProgram& out) {
        candidates_ = from;
        prunedInto(cell, out);
        if (out.length == 0 || out.leaves <= splitAbove) return;
        programWords_.resize(out.first); // the finer cells' programs serve instead
        const Kept parent = snapshot();
        const glm::vec3 size = (cell.max - cell.min) / static_cast<float>(gpu::kCsgSplit);
        const glm::uvec3 last(gpu::kCsgSplit - 1);
        out.split.resize(std::size_t(gpu::kCsgSplit) * gpu::kCsgSplit * gpu::kCsgSplit);
        const auto subCell = [&](const glm::uvec3& c) {
            const glm::vec3 lo = cell.min + size * glm::vec3(c);
            // The outer walls are the cell's own, so that the finer cells cover it exactly.
            return Aabb{lo, glm::mix(lo + size, cell.max, glm::vec3(glm::equal(c, last)))};
        };
        const auto subProgram = [&](const glm::uvec3& c) -> CellProgram& { return out.split[c.x + gpu::kCsgSplit * (c.y + gpu::kCsgSplit * c.z)]; };
        out.length = 0;
        pruneCells(glm::uvec3(0), glm::uvec3(gpu::kCsgSplit), subCell, subProgram, std::numeric_limits<std::uint32_t>::max(), &parent);
    }

    Kept snapshot() const {
        Kept k;
        k.first.reserve(groups_.size() + 1);
        for (std::uint32_t node : groups_) {
            k.first.push_back(static_cast<std::uint32_t>(k.children.size()));
            k.children.insert(k.children.end(), kept_[node].begin(), kept_[node].end());
        }
        k.first.push_back(static_cast<std::uint32_t>(k.children.size()));
        return k;
    }

    const CsgTree& tree_;
    std::span<const LeafExtent> leaves_;
    std::span<const std::array<std::uint32_t, 2>> operators_; // per group node: its operator record, unswapped and swapped
    std::span<const gpu::GpuCsgNode> nodes_;
    float slack_; // margin for the device's rounding against the host's
    float emptyAbove_;
    float motionReach_; // a leaf moved this far changes its distance by at most as much
    bool halve_;                                // pruneCells halves its ranges (false: each cell alone)
    std::uint32_t thread_;                      // which programWords this pruner writes
    std::vector<std::uint32_t>& programWords_;  // its cells' program records
    const Kept* candidates_ = nullptr;             // the children to try; null: all
    std::vector<std::vector<std::uint32_t>> kept_; // per group node: the children left, in order
    std::vector<std::size_t> need_;                // per node: its pruned program's stack
    std::vector<std::size_t> needs_;               // scratch
    std::vector<std::uint32_t> groups_;            // the group nodes, in order
    std::vector<std::uint32_t> groupSlot_;         // per node: its place in groups_ (a group's)

    void prunedInto(const Aabb& cell, CellProgram& out) {
        out.thread = thread_;
        out.first = static_cast<std::uint32_t>(programWords_.size());
        out.leaves = out.cost = 0;
        const Interval tree = prune(0, cell);
        out.lo = tree.lo;
        if (!(tree.lo > emptyAbove_)) emit(0, programWords_, out.leaves, out.cost);
        out.length = static_cast<std::uint32_t>(programWords_.size()) - out.first;
    }

    // A leaf's interval over the cell, for leaves moved up to motionReach_.
    float leafLowerEnd(std::uint32_t index, const Aabb& cell) const { return leafLower(leaves_[index], cell) - motionReach_; }
    float leafUpperEnd(std::uint32_t index, const Aabb& cell) const { return leafUpper(leaves_[index], cell) + motionReach_; }

    Interval prune(std::uint32_t index, const Aabb& cell) {
        const CsgTreeNode& node = tree_.nodes[index];
        if (node.childCount == 0) {
            need_[index] = 1;
            return {leafLowerEnd(index, cell), leafUpperEnd(index, cell)};
        }
        const CsgOperator op = node.object->csgOperator;
        const float k = node.blend, margin = node.blend + slack_;
        std::vector<std::uint32_t>& kept = kept_[index];
        kept.clear();
        // The fold so far lies within [acc.lo, acc.hi]: the hard operator's bounds (the children's
        // smallest lo and hi for a union), moved by the most a smooth fold of that many children
        // moves it (csgUnionLowering; the intersection and subtraction mirror the union).
        Interval hard, acc;
        const std::uint32_t* candidates = candidates_ ? candidates_->children.data() + candidates_->first[groupSlot_[index]] : nullptr;
        const std::size_t count = candidates ? candidates_->first[groupSlot_[index] + 1] - candidates_->first[groupSlot_[index]] : node.childCount;
        for (std::size_t j = 0; j < count; ++j) {
            const std::uint32_t i = candidates ? candidates[j] : static_cast<std::uint32_t>(j);
            const std::uint32_t child = node.firstChild + i;
            Interval c;
            if (tree_.nodes[child].childCount == 0) {
                // A union's leaf whose lower end alone drops it (below) needs no upper end.
                c.lo = leafLowerEnd(child, cell);
                if (op == CsgOperator::Union && j > 0 && c.lo >= acc.hi + margin) continue;
                c.hi = leafUpperEnd(child, cell);
            } else {
                c = prune(child, cell);
            }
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

// The blend radii the tree's operators apply most, at most kCsgBlendSlots of them, most applied
// first (a node of c children applies its k c - 1 times; ties: the first in the tree), to the bit.
std::vector<float> mostAppliedBlends(const CsgTree& tree) {
    std::vector<std::pair<float, std::uint64_t>> uses; // radius, applications; in the tree's order
    std::unordered_map<std::uint32_t, std::size_t> at;  // a radius's bits -> its entry
    for (const CsgTreeNode& node : tree.nodes) {
        if (node.childCount < 2) continue;
        const auto [it, added] = at.try_emplace(std::bit_cast<std::uint32_t>(node.blend), uses.size());
        if (added) uses.emplace_back(node.blend, 0);
        uses[it->second].second += node.childCount - 1;
    }
    std::stable_sort(uses.begin(), uses.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<float> radii;
    for (std::size_t i = 0; i < std::min<std::size_t>(uses.size(), gpu::kCsgBlendSlots); ++i) radii.push_back(uses[i].first);
    return radii;
}

// Grids and their cells into the word array (layout in shaders/gpu_types.h), equal programs once.
class GridWriter {
public:
    GridWriter(std::vector<std::uint32_t>& words, std::span<const std::vector<std::uint32_t>> programWords)
        : words_(words), programWords_(programWords) {}
    CsgPruningStats stats;

    // Writes a grid, its header and then its cells; returns its first word.
    std::uint32_t write(const glm::vec3& origin, const glm::vec3& cellSize, const glm::uvec3& dims, std::span<const CellProgram> cells,
                        float margin) {
        const std::size_t base = words_.size();
        words_.insert(words_.end(), {floatWord(origin.x), floatWord(origin.y), floatWord(origin.z), floatWord(1.0f / cellSize.x),
                                     floatWord(1.0f / cellSize.y), floatWord(1.0f / cellSize.z), dims.x, dims.y, dims.z,
                                     floatWord(margin)});
        writeCells(cells);
        return static_cast<std::uint32_t>(base);
    }

private:
    // Writes a table of cells (a split cell's finer ones have no header: the shader finds them from
    // where the point lies in the split cell); returns its first word.
    std::uint32_t writeCells(std::span<const CellProgram> cells) {
        const std::size_t table = words_.size();
        words_.resize(table + cells.size() * gpu::kCsgCellWords);
        for (std::size_t cell = 0; cell < cells.size(); ++cell) {
            const CellProgram& p = cells[cell];
            std::array<std::uint32_t, gpu::kCsgCellWords> entry{};
            if (!p.split.empty()) {
                entry = {writeCells(p.split), gpu::kCsgSplitCell, 0u, 0u};
                ++stats.splitCells;
            } else if (p.length == 0) { // an empty cell: its distance bound where the program would start
                entry = {floatWord(p.lo), 0u, 0u, 0u};
                ++stats.cells;
                ++stats.emptyCells;
            } else {
                // Appended, then taken back where an equal program is already there.
                const ProgramAt at{static_cast<std::uint32_t>(words_.size()), p.length};
                const std::vector<std::uint32_t>& from = programWords_[p.thread];
                words_.insert(words_.end(), from.begin() + p.first, from.begin() + p.first + p.length);
                const auto [it, added] = shared_.insert(at);
                if (!added) words_.resize(at.first);
                entry = {it->first, at.length, p.leaves, p.cost};
                ++stats.cells;
                stats.programs = static_cast<std::uint32_t>(shared_.size());
                const double withPrograms = stats.cells - stats.emptyCells;
                stats.meanLeaves += (p.leaves - stats.meanLeaves) / withPrograms;
                stats.maxLeaves = std::max(stats.maxLeaves, p.leaves);
            }
            std::copy(entry.begin(), entry.end(), words_.begin() + static_cast<std::ptrdiff_t>(table + cell * gpu::kCsgCellWords));
        }
        if (words_.size() >= (std::size_t(1) << 31)) throw std::runtime_error("the CSG pruning grids need more than 2^31 words");
        return static_cast<std::uint32_t>(table);
    }

    // A program written in words_, compared and hashed by its words.
    struct ProgramAt {
        std::uint32_t first, length;
    };
    struct ProgramHash {
        const std::vector<std::uint32_t>* words;
        std::size_t operator()(const ProgramAt& p) const {
            return std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(words->data() + p.first), p.length * sizeof(std::uint32_t)));
        }
    };
    struct ProgramEqual {
        const std::vector<std::uint32_t>* words;
        bool operator()(const ProgramAt& a, const ProgramAt& b) const {
            return a.length == b.length && std::equal(words->begin() + a.first, words->begin() + a.first + a.length, words->begin() + b.first);
        }
    };
    std::vector<std::uint32_t>& words_;
    std::span<const std::vector<std::uint32_t>> programWords_; // per pruning thread: its cells' records
    std::unordered_set<ProgramAt, ProgramHash, ProgramEqual> shared_{0, ProgramHash{&words_}, ProgramEqual{&words_}}; // the programs written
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

CsgGridPlacement appendCsgPruningGrid(const CsgTree& tree, const CsgProgramRange& whole, const Aabb& region, float margin,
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

    CsgGridPlacement placement;
    const std::vector<float> slotted = mostAppliedBlends(tree);
    for (std::size_t slot = 0; slot < slotted.size(); ++slot) placement.blendSlots[static_cast<glm::length_t>(slot)] = slotted[slot];
    const auto blendSlot = [&](float blend) {
        const auto it = std::find_if(slotted.begin(), slotted.end(), [&](float k) { return std::bit_cast<std::uint32_t>(k) == std::bit_cast<std::uint32_t>(blend); });
        return it == slotted.end() ? 0u : static_cast<std::uint32_t>(it - slotted.begin()) + 1u;
    };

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
            nodes.push_back(csgOperatorRecord(node.object->csgOperator, node.blend, swap == 1, blendSlot(node.blend)));
        }
    }
    const float slack = 1e-4f * glm::length(extent);

    // Every cell's program, pruned in blocks of buildBlock^3 cells (Pruner::pruneCells), the blocks
    // shared among the threads.
    const auto cellBox = [&](const glm::uvec3& c) {
        const glm::vec3 lo = region.min + cellSize * glm::vec3(c);
        return Aabb{lo, lo + cellSize};
    };
    std::vector<CellProgram> programs(cellCount);
    const auto cellProgram = [&](const glm::uvec3& c) -> CellProgram& { return programs[c.x + dims.x * (c.y + dims.y * c.z)]; };
    const std::uint32_t block = std::max(options.buildBlock, 1u);
    const glm::uvec3 blocks = (dims + block - 1u) / block;
    const std::uint32_t blockCount = blocks.x * blocks.y * blocks.z;
    const unsigned threadCount = std::clamp(std::thread::hardware_concurrency(), 1u, std::min(blockCount, 16u));
    std::vector<std::vector<std::uint32_t>> programWords(threadCount);
    {
        std::vector<std::jthread> threads;
        for (unsigned t = 0; t < threadCount; ++t) {
            threads.emplace_back([&, t] {
                Pruner pruner(tree, leaves, operators, nodes, slack, options.emptyAbove, options.motionReach, block > 1, t, programWords[t]);
                for (std::uint32_t b = t; b < blockCount; b += threadCount) {
                    const glm::uvec3 first = block * glm::uvec3(b % blocks.x, (b / blocks.x) % blocks.y, b / (blocks.x * blocks.y));
                    pruner.pruneCells(first, glm::min(first + block, dims), cellBox, cellProgram, options.splitAbove, nullptr);
                }
            });
        }
    }

    const std::uint32_t base = static_cast<std::uint32_t>(words.size());
    placement.firstWord = base;
    GridWriter writer(words, programWords);
    writer.write(region.min, cellSize, dims, programs, margin);
    if (stats) {
        *stats = writer.stats;
        stats->fullLeaves = whole.leaves;
        stats->targetCells = options.targetCells;
        stats->words = static_cast<std::uint32_t>(std::min<std::size_t>(words.size() - base, std::numeric_limits<std::uint32_t>::max()));
    }
    return placement;
}

} // namespace hart
