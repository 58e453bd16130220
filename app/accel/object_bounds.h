// Early-out bounds in object space: exact analytic ones where a primitive's extent is known in
// closed form, otherwise the paper's sampling estimator made conservative (numerical_bounds.h).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gpu_context.h"
#include "scene/primitive_table.h"
#include "scene/scene.h"

namespace hart {

struct ObjectBound {
    glm::vec3 sphereCentre{0.0f};
    float sphereRadius = 0.0f;
    glm::vec3 boxMin{0.0f};
    glm::vec3 boxMax{0.0f};

    bool operator==(const ObjectBound&) const = default;
};

// False for primitives whose extent has no closed form (the Mandelbulb).
bool hasAnalyticBound(PrimitiveType type);

// Exact bounds from primitive_extent: the box is the tight AABB; the sphere is the smaller of
// the tight origin-centred sphere and the sphere around the AABB's centre.
ObjectBound analyticBound(PrimitiveType type, std::span<const float> params);

// A CSG group's bound in its frame, from the operators' rules (scene/csg.h, csgGroupAabb), for
// leaves that may each move up to motionReach (in its frame's units) from where the file puts
// them: that moves the group's distance by at most as much, so the bound holds every point
// where the still group's distance is at most motionReach.
ObjectBound groupBound(const SceneObject& group, float motionReach = 0.0f);

// One bound per scene object (in scene order), a group's for the scene's motion (SceneMotion).
// With allObjects false, objects whose bound is None get an empty bound (nothing to estimate); a
// BVH needs every object's, so it passes true.
// Identical shapes (type and parameters) are estimated numerically once. Numerical estimation runs the
// real distance functions on gpu.
std::vector<ObjectBound> computeObjectBounds(const Scene& scene, BoundEstimator estimator, const GpuContext& gpu,
                                             bool allObjects = false);

} // namespace hart
