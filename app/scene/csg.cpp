#include "scene/csg.h"

#include <algorithm>
#include <array>
#include <vector>

namespace hart {
namespace {

constexpr std::array kOperators{
    CsgOperatorInfo{CsgOperator::Union, "union"},
    CsgOperatorInfo{CsgOperator::Intersection, "intersection"},
    CsgOperatorInfo{CsgOperator::Subtraction, "subtraction"},
};

// The child's box in the group's frame, for points where its distance (in the group's units) is
// at most grow.
Aabb childAabb(const SceneObject& child, float grow) {
    const float ownGrow = grow / child.scale; // the child's distances are in its own units
    Aabb local = child.isGroup() ? csgGroupAabb(child, ownGrow) : primitiveObjectAabb(child.type, child.params);
    if (!child.isGroup()) {
        local.min -= ownGrow;
        local.max += ownGrow;
    }
    return transformedAabb(local, child);
}

} // namespace

std::span<const CsgOperatorInfo> allCsgOperators() { return kOperators; }

std::string_view csgOperatorName(CsgOperator op) {
    for (const CsgOperatorInfo& info : kOperators) {
        if (info.op == op) return info.name;
    }
    return "?";
}

std::optional<CsgOperator> findCsgOperator(std::string_view name) {
    for (const CsgOperatorInfo& info : kOperators) {
        if (info.name == name) return info.op;
    }
    return std::nullopt;
}

float csgUnionLowering(float blend, std::size_t children) {
    if (children < 2) return 0.0f;
    return blend * std::min(1.0f, 0.25f * static_cast<float>(children - 1));
}

std::size_t csgLeafCount(const SceneObject& group) {
    if (!group.isGroup()) return 1;
    std::size_t leaves = 0;
    for (const SceneObject& child : group.children) leaves += csgLeafCount(child);
    return leaves;
}

double objectEvaluationCost(const SceneObject& object) {
    if (!object.isGroup()) return primitiveInfo(object.type).evaluationCost;
    double cost = 0.0;
    for (const SceneObject& child : object.children) cost += objectEvaluationCost(child);
    return cost;
}

std::string_view objectTypeName(PrimitiveType type) { return type == PrimitiveType::Csg ? "group" : primitiveInfo(type).name; }

std::size_t csgFoldStackNeed(std::span<const std::size_t> c) {
    if (c.empty()) return 1;
    std::size_t need = c[0];
    if (c.size() >= 2) need = std::min(std::max(c[0], 1 + c[1]), std::max(c[1], 1 + c[0]));
    for (std::size_t i = 2; i < c.size(); ++i) need = std::max(need, 1 + c[i]);
    return need;
}

bool csgSwapsFirstTwo(std::span<const std::size_t> childNeeds) { return childNeeds.size() >= 2 && childNeeds[1] > childNeeds[0]; }

std::size_t csgStackNeed(const SceneObject& object) {
    if (!object.isGroup() || object.children.empty()) return 1;
    std::vector<std::size_t> needs;
    needs.reserve(object.children.size());
    for (const SceneObject& child : object.children) needs.push_back(csgStackNeed(child));
    return csgFoldStackNeed(needs);
}

Aabb csgGroupAabb(const SceneObject& group, float grow) {
    const auto& c = group.children;
    if (c.empty()) return {glm::vec3(0.0f), glm::vec3(0.0f)};
    if (group.csgOperator == CsgOperator::Subtraction) return childAabb(c[0], grow);
    if (group.csgOperator == CsgOperator::Union) {
        const float reach = grow + csgUnionLowering(group.blend, c.size());
        Aabb box = childAabb(c[0], reach);
        for (std::size_t i = 1; i < c.size(); ++i) {
            const Aabb next = childAabb(c[i], reach);
            box = {glm::min(box.min, next.min), glm::max(box.max, next.max)};
        }
        return box;
    }
    Aabb box = childAabb(c[0], grow);
    for (std::size_t i = 1; i < c.size(); ++i) {
        const Aabb next = childAabb(c[i], grow);
        box = {glm::max(box.min, next.min), glm::min(box.max, next.max)};
    }
    if (glm::any(glm::greaterThan(box.min, box.max))) { // disjoint: nothing is inside
        const glm::vec3 middle = 0.5f * (box.min + box.max);
        return {middle, middle};
    }
    return box;
}

} // namespace hart
