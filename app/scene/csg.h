// CSG groups in the scene model: their operators' names, the limits of the GPU evaluator, and
// what the host knows of a group without evaluating it: conservative bounds, leaf counts and the
// evaluation stack its post-order program needs (the same order accel/csg_program.cpp emits).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "scene/primitive_extent.h"
#include "scene/scene.h"

namespace hart {

// Groups nest at most this deep (the reader's recursion, and a tree a person can still read).
inline constexpr std::size_t kCsgMaxDepth = 64;

struct CsgOperatorInfo {
    CsgOperator op;
    std::string_view name; // the scene-file "type"
};
std::span<const CsgOperatorInfo> allCsgOperators();
std::string_view csgOperatorName(CsgOperator op);
std::optional<CsgOperator> findCsgOperator(std::string_view name);

// Primitives under the group, at every depth (1 for a primitive).
std::size_t csgLeafCount(const SceneObject& group);

// One evaluation of the object in units of PrimitiveInfo::evaluationCost: its primitive's, or
// for a group its leaves' summed.
double objectEvaluationCost(const SceneObject& object);

// The object's type as messages and reports name it: the primitive's name, or "group".
std::string_view objectTypeName(PrimitiveType type);

// Distances the group's program holds at once: a leaf 1; a group folds its children left, the
// first two in whichever order needs less, max(min-order need of c0 and c1, 1 + need(c_i), i >= 2).
std::size_t csgStackNeed(const SceneObject& object);

// The same rule over a fold's children given their own needs, in the children's order (a
// pruned tree's, accel/csg_pruning.cpp, as well as the scene's).
std::size_t csgFoldStackNeed(std::span<const std::size_t> childNeeds);

// Whether the first two children are evaluated second-first: where that needs the smaller stack.
bool csgSwapsFirstTwo(std::span<const std::size_t> childNeeds);

// How far a smooth union of `children` folded left can lie below the smallest of them: k/4 for
// two (the quadratic smooth minimum lowers the hard one by at most that, where a = b), and for
// more min(k, (n - 1) k / 4): with x = min - fold, a fold adds at most k/4 to x, and leaves it
// below d + (k - d)^2 / (4k) < k, d being how far the child lies above the fold so far.
float csgUnionLowering(float blend, std::size_t children);

// A box in the group's frame holding every point where the group's distance is at most grow
// (grow 0: its surface and inside). Conservative by the operators' bounds: a union lies in the
// union of its children's boxes, each grown by csgUnionLowering more, an intersection in each
// child's (a smooth one only raises the hard maximum, fold by fold), a subtraction in its first
// child's. An intersection of disjoint boxes is a point at their middle (nothing is inside).
Aabb csgGroupAabb(const SceneObject& group, float grow = 0.0f);

} // namespace hart
