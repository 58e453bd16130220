// The acceleration a scene is prepared and traced with, as settings (render/scene_setup.h acts on
// them; shared_flags.h reads them from the command line).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "options/option_values.h"

namespace hart {

// What fills the acceleration flags a user leaves out (--accel).
enum class AccelPreset {
    Auto,  // the fastest correct configuration measured on lavapipe: ray culling under a box BVH (none for a scene of one leaf)
    Paper, // the paper's: no BVH, each object's own early out, the per-step query (brute force)
};

template <>
struct OptionTable<AccelPreset> {
    static constexpr std::array<OptionValue<AccelPreset>, 2> values{{
        {AccelPreset::Auto, "auto", "the fastest measured: ray culling under a box BVH (none for 4 objects or fewer), the tiled path from 4 objects"},
        {AccelPreset::Paper, "paper", "the paper's: no BVH, each object's own early out, every object at every step"},
    }};
};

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
    // The BVH is --accel auto's, not asked for (no --bvh, --bvh-build or --bvh-leaf-size): for
    // ray culling, prepareScene leaves it out where the whole scene fits one leaf, since a BVH of
    // one leaf adds a node test to every ray and culls nothing culling without one does not.
    bool bvhByPreset = false;
    CsgPruning csgPruning = CsgPruning::Grid;
    std::optional<std::uint32_t> csgGridCells; // overrides the scene's (Scene::csgGridCells): --csg-cells
};

} // namespace hart
