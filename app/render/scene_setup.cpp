#include "render/scene_setup.h"

#include <chrono>
#include <stdexcept>

namespace hart {
namespace {

[[noreturn]] void badValue(const std::string& flag, const std::string& name, const char* expected) {
    throw std::runtime_error(flag + " " + name + ": expected " + expected);
}

} // namespace

BoundKind parseBoundKind(const std::string& name, const std::string& flag) {
    if (name == "none") return BoundKind::None;
    if (name == "sphere") return BoundKind::Sphere;
    if (name == "box") return BoundKind::Box;
    badValue(flag, name, "none, sphere or box");
}

BoundEstimator parseBoundEstimator(const std::string& name, const std::string& flag) {
    if (name == "auto") return BoundEstimator::Auto;
    if (name == "analytic") return BoundEstimator::Analytic;
    if (name == "numerical") return BoundEstimator::Numerical;
    badValue(flag, name, "auto, analytic or numerical");
}

BvhKind parseBvhKind(const std::string& name, const std::string& flag) {
    if (name == "none") return BvhKind::None;
    if (name == "sphere") return BvhKind::Sphere;
    if (name == "box") return BvhKind::Box;
    badValue(flag, name, "none, sphere or box");
}

Traversal parseTraversal(const std::string& name, const std::string& flag) {
    if (name == "paper") return Traversal::Paper;
    if (name == "pruned") return Traversal::Pruned;
    if (name == "nearest") return Traversal::Nearest;
    if (name == "ray") return Traversal::Ray;
    badValue(flag, name, "paper, pruned, nearest or ray");
}

BvhBuildMethod parseBvhBuild(const std::string& name, const std::string& flag) {
    if (name == "paper") return BvhBuildMethod::Paper;
    if (name == "binned") return BvhBuildMethod::BinnedSah;
    badValue(flag, name, "paper or binned");
}

const char* boundKindName(BoundKind kind) {
    switch (kind) {
    case BoundKind::None: return "none";
    case BoundKind::Sphere: return "sphere";
    case BoundKind::Box: return "box";
    }
    return "?";
}

const char* boundEstimatorName(BoundEstimator estimator) {
    switch (estimator) {
    case BoundEstimator::Auto: return "auto";
    case BoundEstimator::Analytic: return "analytic";
    case BoundEstimator::Numerical: return "numerical";
    }
    return "?";
}

const char* bvhKindName(BvhKind kind) {
    switch (kind) {
    case BvhKind::None: return "none";
    case BvhKind::Sphere: return "sphere";
    case BvhKind::Box: return "box";
    }
    return "?";
}

const char* traversalName(Traversal traversal) {
    switch (traversal) {
    case Traversal::Linear: return "none";
    case Traversal::Paper: return "paper";
    case Traversal::Pruned: return "pruned";
    case Traversal::Nearest: return "nearest";
    case Traversal::Ray: return "ray";
    }
    return "?";
}

AccelerationOptions parseAccelerationFlags(const AccelerationFlags& flags) {
    AccelerationOptions a;
    a.estimator = parseBoundEstimator(flags.boundEstimator, "--bound-estimator");
    a.bvh = parseBvhKind(flags.bvh, "--bvh");
    a.traversal = parseTraversal(flags.bvhTraversal, "--bvh-traversal");
    a.bvhBuild = parseBvhBuild(flags.bvhBuild, "--bvh-build");
    a.bvhLeafSize = flags.bvhLeafSize;
    if (flags.bounds == "auto") a.autoBounds = true;
    else if (!flags.bounds.empty()) a.bounds = parseBoundKind(flags.bounds, "--bounds");
    if (flags.boundThreshold > 0.0f) a.boundThreshold = flags.boundThreshold;
    return a;
}

PreparedScene prepareScene(const Scene& source, const AccelerationOptions& options, const GpuContext& gpu, const CalibrationView& view) {
    PreparedScene prepared;
    prepared.scene = source;
    Scene& scene = prepared.scene;
    if (options.bounds) {
        for (SceneObject& object : scene.objects) object.bound = *options.bounds;
    }
    if (options.boundThreshold) scene.march.boundThreshold = *options.boundThreshold;
    if (options.relaxation) scene.march.relaxation = *options.relaxation;

    const bool withBvh = options.bvh != BvhKind::None;
    const bool culled = options.traversal == Traversal::Ray;
    const auto start = std::chrono::steady_clock::now();
    prepared.bounds = computeObjectBounds(scene, options.estimator, gpu, withBvh || culled || options.autoBounds);
    prepared.boundsMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (withBvh) {
        BvhBuildOptions build{.method = options.bvhBuild,
                              .nodeBound = options.bvh == BvhKind::Sphere ? BvhNodeBound::Sphere : BvhNodeBound::Box};
        if (options.bvhLeafSize) build.maxLeafSize = options.bvhLeafSize;
        else if (options.bvhBuild == BvhBuildMethod::Paper) build.maxLeafSize = 1;
        prepared.bvh = buildBvh(bvhInputs(scene, prepared.bounds), build);
        prepared.traversal = options.traversal;
    } else if (culled) {
        prepared.traversal = Traversal::Ray; // culling needs no BVH: every object's bound is tested
    }
    if (options.autoBounds) {
        const auto autoStart = std::chrono::steady_clock::now();
        prepared.autoBounds = chooseAutoBounds(gpu, scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr, prepared.traversal, view);
        prepared.autoBoundsMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - autoStart).count();
    }
    return prepared;
}

} // namespace hart
