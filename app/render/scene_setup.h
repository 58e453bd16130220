// From a loaded scene to what the renderer needs: the acceleration settings applied, every
// object's early-out bound, and the BVH. Shared by hart render, hart bench and the demo.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/auto_bounds.h"
#include "accel/bvh_builder.h"
#include "gpu/gpu_context.h"
#include "accel/object_bounds.h"
#include "scene/scene.h"
#include "render/trace_pipeline.h"

namespace hart {

enum class BvhKind { None, Sphere, Box };

struct AccelerationOptions {
    std::optional<BoundKind> bounds;          // overrides every object's; nullopt keeps the scene's
    bool autoBounds = false;                  // --bounds auto: chosen per type for the view (auto_bounds.h)
    BoundEstimator estimator = BoundEstimator::Auto;
    std::optional<float> boundThreshold;      // overrides the scene's march.bound_threshold
    std::optional<float> relaxation;          // overrides the scene's march.relaxation
    BvhKind bvh = BvhKind::None;
    Traversal traversal = Traversal::Pruned;  // with a BVH; without one, Ray still culls, others mean brute force
    BvhBuildMethod bvhBuild = BvhBuildMethod::BinnedSah;
    std::uint32_t bvhLeafSize = 0;            // 0: the method's default (paper: 1)
};

struct PreparedScene {
    Scene scene;                      // with the overrides applied
    std::vector<ObjectBound> bounds;  // one per object, object space
    std::optional<FlatBvh> bvh;
    Traversal traversal = Traversal::Linear;
    double boundsMs = 0.0;            // estimating the bounds (analytic ones take microseconds)
    std::optional<AutoBoundsChoice> autoBounds; // what --bounds auto chose, and why
    double autoBoundsMs = 0.0;        // its counting renders
};

// `view` is what --bounds auto chooses for; it is needed only then.
PreparedScene prepareScene(const Scene& scene, const AccelerationOptions& options, const GpuContext& gpu,
                           const CalibrationView& view = {});

// The acceleration flags as typed, shared by hart render and hart-demo.
struct AccelerationFlags {
    std::string bounds;               // --bounds (none, sphere, box or auto); empty: each object's own
    std::string boundEstimator = "auto";
    float boundThreshold = 0.0f;      // --bound-threshold; 0: the scene's
    std::string bvh = "none";
    std::string bvhTraversal = "pruned";
    std::string bvhBuild = "binned";
    unsigned bvhLeafSize = 0;         // --bvh-leaf-size; 0: the build method's default
};

// Throws std::runtime_error naming the flag and what it expects.
AccelerationOptions parseAccelerationFlags(const AccelerationFlags& flags);

// Flag values to settings; each throws std::runtime_error naming the flag and what it expects.
BoundKind parseBoundKind(const std::string& name, const std::string& flag);
BoundEstimator parseBoundEstimator(const std::string& name, const std::string& flag);
BvhKind parseBvhKind(const std::string& name, const std::string& flag);
Traversal parseTraversal(const std::string& name, const std::string& flag);
BvhBuildMethod parseBvhBuild(const std::string& name, const std::string& flag);

const char* boundKindName(BoundKind kind);
const char* boundEstimatorName(BoundEstimator estimator);
const char* bvhKindName(BvhKind kind);
const char* traversalName(Traversal traversal);

} // namespace hart
