#include "render/scene_setup.h"

#include <chrono>

#include "util/usage_error.h"

namespace hart {

void setSceneMotion(Scene& scene, double amplitude, const std::string& sceneFile) {
    if (amplitude > 0.0 && !scene.hasGroups()) {
        throw UsageError("--motion: moves the primitives inside CSG groups, and " + sceneFile + " has none (its objects stay where they are)");
    }
    scene.motion.amplitude = static_cast<float>(amplitude);
}

void checkCsgCellsFlag(const Scene& scene, unsigned cells, const std::string& sceneFile) {
    if (cells != 0 && !scene.hasGroups()) {
        throw UsageError("--csg-cells " + std::to_string(cells) + ": sizes the pruning grids of CSG groups, and " + sceneFile + " has none");
    }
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
    prepared.csgPruning = options.csgPruning;
    if (options.csgGridCells) scene.csgGridCells = *options.csgGridCells;

    const bool culled = options.traversal == Traversal::Ray;
    const std::uint32_t leafSize = options.bvhLeafSize ? options.bvhLeafSize : BvhBuildOptions{}.maxLeafSize;
    prepared.bvhLeftOut = options.bvhByPreset && culled && options.bvh != BvhKind::None && scene.objects.size() <= leafSize;
    const bool withBvh = options.bvh != BvhKind::None && !prepared.bvhLeftOut;
    const auto start = std::chrono::steady_clock::now();
    prepared.bounds = computeObjectBounds(scene, options.estimator, gpu, withBvh || culled || options.autoBounds);
    prepared.boundsMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (withBvh) {
        BvhBuildOptions build{.method = options.bvhBuild, .nodeBound = options.bvh};
        if (options.bvhLeafSize) build.maxLeafSize = options.bvhLeafSize;
        else if (options.bvhBuild == BvhBuildMethod::Paper) build.maxLeafSize = 1;
        prepared.bvh = buildBvh(bvhInputs(scene, prepared.bounds), build);
        prepared.traversal = options.traversal;
    } else if (culled) {
        prepared.traversal = Traversal::Ray; // culling needs no BVH: every object's bound is tested
    }
    if (options.autoBounds) {
        const auto autoStart = std::chrono::steady_clock::now();
        prepared.autoBounds = chooseAutoBounds(gpu, scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr, prepared.traversal, view,
                                               prepared.csgPruning);
        prepared.autoBoundsMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - autoStart).count();
    }
    return prepared;
}

} // namespace hart
