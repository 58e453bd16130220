#include "accel/csg_program.h"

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
    explicit ProgramWriter(std::vector<gpu::GpuCsgNode>& nodes) : nodes_(nodes) {}

    void write(const SceneObject& object, const Frame& frame, CsgProgramRange& range) {
        if (!object.isGroup()) {
            writeLeaf(object, frame, range);
            return;
        }
        const auto& c = object.children;
        // The first two in the order that needs the smaller stack (csgStackNeed's rule).
        const bool swapFirst = c.size() >= 2 && csgStackNeed(c[1]) > csgStackNeed(c[0]);
        const std::size_t firstChild = swapFirst ? 1 : 0;
        write(c[firstChild], childFrame(frame, c[firstChild]), range);
        for (std::size_t i = 1; i < c.size(); ++i) {
            const std::size_t next = i == 1 ? 1 - firstChild : i;
            write(c[next], childFrame(frame, c[next]), range);
            gpu::GpuCsgNode op{};
            op.params0 = glm::vec4(object.blend * frame.scale, 0.0f, 0.0f, 0.0f);
            op.info = glm::uvec4(static_cast<std::uint32_t>(object.csgOperator), 0u, 0u, i == 1 && swapFirst ? 1u : 0u);
            push(op, range);
        }
    }

private:
    std::vector<gpu::GpuCsgNode>& nodes_;

    void push(const gpu::GpuCsgNode& node, CsgProgramRange& range) {
        nodes_.push_back(node);
        ++range.count;
    }

    void writeLeaf(const SceneObject& leaf, const Frame& frame, CsgProgramRange& range) {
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

CsgProgramRange appendCsgProgram(const SceneObject& group, std::vector<gpu::GpuCsgNode>& nodes) {
    if (!group.isGroup() || group.children.empty()) throw std::invalid_argument("appendCsgProgram: a group with children expected");
    if (csgStackNeed(group) > gpu::kCsgStackSize) throw std::invalid_argument("appendCsgProgram: the group needs more than kCsgStackSize");
    CsgProgramRange range;
    range.first = static_cast<std::uint32_t>(nodes.size());
    ProgramWriter(nodes).write(group, Frame{}, range);
    return range;
}

} // namespace hart
