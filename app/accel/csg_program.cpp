#include "accel/csg_program.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "accel/scene_gpu.h"
#include "scene/csg.h"
#include "scene/object_transform.h"

namespace hart {
namespace {

// An affine map p -> linear * p + offset, and the factor that takes distances in its target
// frame back to the frame it starts from.
struct Frame {
    glm::mat3 linear{1.0f};
    glm::vec3 offset{0.0f};
    float scale = 1.0f;
};

// The child's frame seen from the group's: p_child = R^T (p - t) / s, after the map to the group.
Frame childFrame(const Frame& group, const SceneObject& child) {
    const glm::mat3 toChild = glm::transpose(objectRotation(child.rotationDegrees)) / child.scale;
    return {toChild * group.linear, toChild * (group.offset - child.position), group.scale * child.scale};
}

class ProgramWriter {
public:
    ProgramWriter(std::vector<gpu::GpuCsgNode>& nodes, CsgTree* tree) : nodes_(nodes), tree_(tree) {}

    // treeNode: the object's node in tree_, when there is one.
    void write(const SceneObject& object, const Frame& frame, CsgProgramRange& range, std::uint32_t treeNode) {
        if (tree_) tree_->nodes[treeNode].object = &object;
        if (!object.isGroup()) {
            writeLeaf(object, frame, range, treeNode);
            return;
        }
        const auto& c = object.children;
        std::uint32_t firstChildNode = 0;
        if (tree_) {
            firstChildNode = static_cast<std::uint32_t>(tree_->nodes.size());
            tree_->nodes.resize(tree_->nodes.size() + c.size());
            CsgTreeNode& node = tree_->nodes[treeNode];
            node.firstChild = firstChildNode;
            node.childCount = static_cast<std::uint32_t>(c.size());
            node.blend = object.blend * frame.scale;
        }
        // The first two in the order that needs the smaller stack (csgStackNeed's rule).
        const bool swapFirst = c.size() >= 2 && csgSwapsFirstTwo(std::array{csgStackNeed(c[0]), csgStackNeed(c[1])});
        const std::size_t firstChild = swapFirst ? 1 : 0;
        const auto writeChild = [&](std::size_t i) {
            write(c[i], childFrame(frame, c[i]), range, firstChildNode + static_cast<std::uint32_t>(i));
        };
        writeChild(firstChild);
        for (std::size_t i = 1; i < c.size(); ++i) {
            writeChild(i == 1 ? 1 - firstChild : i);
            push(csgOperatorRecord(object.csgOperator, object.blend * frame.scale, i == 1 && swapFirst), range);
        }
    }

private:
    std::vector<gpu::GpuCsgNode>& nodes_;
    CsgTree* tree_;

    void push(const gpu::GpuCsgNode& node, CsgProgramRange& range) {
        nodes_.push_back(node);
        ++range.count;
    }

    void writeLeaf(const SceneObject& leaf, const Frame& frame, CsgProgramRange& range, std::uint32_t treeNode) {
        if (tree_) {
            CsgTreeNode& node = tree_->nodes[treeNode];
            node.record = static_cast<std::uint32_t>(nodes_.size());
            node.toLeaf = frame.linear;
            node.offset = frame.offset;
            node.scale = frame.scale;
        }
        gpu::GpuCsgNode node{};
        const std::array<glm::vec4, 3> rows = affineRowsOf(frame.linear, frame.offset);
        node.toLeaf0 = rows[0];
        node.toLeaf1 = rows[1];
        node.toLeaf2 = rows[2];
        const PackedParams params = packPrimitiveParams(leaf.type, leaf.params);
        node.params0 = params.a;
        node.params1 = params.b;
        node.color = glm::vec4(leaf.color, frame.scale);
        const std::uint32_t cost = primitiveEvaluationCost(leaf.type);
        node.info = glm::uvec4(gpu::kCsgLeaf, static_cast<std::uint32_t>(leaf.type), cost, 0u);
        push(node, range);
        ++range.leaves;
        range.cost += cost;
    }
};

} // namespace

gpu::GpuCsgNode csgOperatorRecord(CsgOperator op, float blend, bool swap, std::uint32_t blendSlot) {
    gpu::GpuCsgNode record{};
    record.params0 = glm::vec4(blend, 0.0f, 0.0f, 0.0f);
    record.info = glm::uvec4(static_cast<std::uint32_t>(op), blendSlot, 0u, swap ? 1u : 0u);
    return record;
}

CsgProgramRange appendCsgProgram(const SceneObject& group, std::vector<gpu::GpuCsgNode>& nodes, CsgTree* tree) {
    if (!group.isGroup() || group.children.empty()) throw std::invalid_argument("appendCsgProgram: a group with children expected");
    if (csgStackNeed(group) > gpu::kCsgStackSize) throw std::invalid_argument("appendCsgProgram: the group needs more than kCsgStackSize");
    CsgProgramRange range;
    range.first = static_cast<std::uint32_t>(nodes.size());
    if (tree) tree->nodes.assign(1, CsgTreeNode{});
    ProgramWriter(nodes, tree).write(group, Frame{}, range, 0);
    return range;
}

std::uint32_t csgProgramWord(std::uint32_t index, const gpu::GpuCsgNode& record) {
    if (index > gpu::kCsgWordRecordMask) throw std::invalid_argument("csgProgramWord: the record index needs more than kCsgWordRecordBits");
    const std::uint32_t slot = record.info.x == gpu::kCsgLeaf ? 0u : record.info.y;
    if (slot > gpu::kCsgBlendSlots) throw std::invalid_argument("csgProgramWord: a blend slot above kCsgBlendSlots");
    return index | (record.info.x << gpu::kCsgWordRecordBits) | (record.info.w != 0u ? gpu::kCsgWordSwapped : 0u) |
           (slot << gpu::kCsgWordBlendShift);
}

} // namespace hart
