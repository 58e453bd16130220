// The acceleration a scene is prepared and traced with, as settings (render/scene_setup.h acts on
// them; shared_flags.h reads them from the command line).
#pragma once

#include <cstdint>
#include <optional>

#include "options/option_values.h"

namespace hart {

struct AccelerationOptions {
    std::optional<BoundKind> bounds;          // overrides every object's; nullopt keeps the scene's
    bool autoBounds = false;                  // --bounds auto: chosen per type for the view (render/auto_bounds.h)
    BoundEstimator estimator = BoundEstimator::Auto;
    std::optional<float> boundThreshold;      // overrides the scene's march.bound_threshold
    std::optional<float> relaxation;          // overrides the scene's march.relaxation
    BvhKind bvh = BvhKind::None;
    Traversal traversal = Traversal::Pruned;  // with a BVH; without one, Ray still culls, others mean brute force
    BvhBuildMethod bvhBuild = BvhBuildMethod::BinnedSah;
    std::uint32_t bvhLeafSize = 0;            // 0: the method's default (paper: 1)
};

} // namespace hart
