#include "accel/object_bounds.h"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "accel/distance_probe.h"
#include "accel/numerical_bounds.h"
#include "scene/csg.h"
#include "scene/primitive_extent.h"

namespace hart {

bool hasAnalyticBound(PrimitiveType type) { return type != PrimitiveType::Mandelbulb; }

namespace {

// The box, and the smaller of the origin-centred sphere and the sphere around the box.
ObjectBound boundFromBox(const Aabb& box, float originRadius) {
    ObjectBound bound{.boxMin = box.min, .boxMax = box.max};
    const glm::vec3 centre = 0.5f * (box.min + box.max);
    const float boxRadius = glm::length(0.5f * (box.max - box.min));
    if (boxRadius < originRadius) {
        bound.sphereCentre = centre;  // e.g. the pyramid: its box's centre sits halfway up
        bound.sphereRadius = boxRadius;
    } else {
        bound.sphereCentre = glm::vec3(0.0f);
        bound.sphereRadius = originRadius;
    }
    return bound;
}

} // namespace

ObjectBound analyticBound(PrimitiveType type, std::span<const float> params) {
    if (!hasAnalyticBound(type)) {
        throw std::invalid_argument(std::string(primitiveInfo(type).name) + " has no analytic bound (use the numerical estimator)");
    }
    return boundFromBox(primitiveObjectAabb(type, params), primitiveBoundingRadius(type, params));
}

ObjectBound groupBound(const SceneObject& group, float motionReach) {
    const Aabb box = csgGroupAabb(group, motionReach);
    return boundFromBox(box, farthestCornerRadius(box));
}

std::vector<ObjectBound> computeObjectBounds(const Scene& scene, BoundEstimator estimator, const GpuContext& gpu,
                                             bool allObjects) {
    using ShapeKey = std::pair<PrimitiveType, std::vector<float>>;
    std::map<ShapeKey, ObjectBound> byShape;
    std::unique_ptr<DistanceProbe> probe;
    std::vector<ObjectBound> bounds;
    bounds.reserve(scene.objects.size());
    for (const SceneObject& object : scene.objects) {
        if (object.bound == BoundKind::None && !allObjects) { // nothing to estimate
            bounds.emplace_back();
            continue;
        }
        if (object.isGroup()) { // analytic whatever the estimator: the estimator samples one primitive
            bounds.push_back(groupBound(object, scene.motion.amplitude / object.scale));
            continue;
        }
        const bool numerical = estimator == BoundEstimator::Numerical ||
                               (estimator == BoundEstimator::Auto && !hasAnalyticBound(object.type));
        if (!numerical) { // closed form, cheaper than a lookup: a million distinct shapes took 1.8 s in a map
            bounds.push_back(analyticBound(object.type, object.params));
            continue;
        }
        ShapeKey key{object.type, object.params};
        auto it = byShape.find(key);
        if (it == byShape.end()) {
            if (!probe) probe = std::make_unique<DistanceProbe>(gpu);
            // Start well outside the shape (the paper starts at its scene boundary, 10).
            NumericalBoundOptions options;
            options.initialRadius = std::max(options.initialRadius, 2.0f * primitiveBoundingRadius(object.type, object.params));
            it = byShape.emplace(std::move(key), estimateBound(*probe, object.type, object.params, options)).first;
        }
        bounds.push_back(it->second);
    }
    return bounds;
}

} // namespace hart
