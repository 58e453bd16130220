#include "options/shared_flags.h"

#include "util/flag_checks.h"

namespace hart {

void addAccelerationFlags(CLI::App& app, AccelerationFlags& f) {
    app.add_option("--bounds", f.bounds,
                   "Early-out bound for every object: " + offeredList<BoundKind>() +
                       ", or auto (per primitive type, by a cost model on small counting renders of this view) (default: each object's)")
        ->check(CLI::IsMember(offeredNames<BoundKind>({"auto"})));
    app.add_option("--bound-estimator", f.boundEstimator, offeredHelp<BoundEstimator>())
        ->check(CLI::IsMember(offeredNames<BoundEstimator>()));
    app.add_option("--bound-threshold", f.boundThreshold, "Early-out threshold (default: the scene's, 0.001)")
        ->check(floatFlag(0.0, kMaxFlagFloat, true, false, "a number > 0"));
    app.add_option("--bvh", f.bvh, "Scene BVH node bounds: " + offeredHelp<BvhKind>())->check(CLI::IsMember(offeredNames<BvhKind>()));
    app.add_option("--bvh-traversal", f.bvhTraversal, offeredHelp<Traversal>())->check(CLI::IsMember(offeredNames<Traversal>()));
    app.add_option("--bvh-build", f.bvhBuild, offeredHelp<BvhBuildMethod>())->check(CLI::IsMember(offeredNames<BvhBuildMethod>()));
    app.add_option("--bvh-leaf-size", f.bvhLeafSize, "Most objects per BVH leaf (default: binned 4, paper 1)")->check(CLI::Range(1u, 64u));
    app.add_option("--path", f.path,
                   "Trace pipeline: auto (default: tiled for --bvh-traversal ray with 4 or more objects; else fragment), " +
                       offeredHelp<TracePath>())
        ->check(CLI::IsMember(offeredNames<TracePath>({"auto"})));
}

AccelerationOptions parseAccelerationFlags(const AccelerationFlags& flags) {
    AccelerationOptions a;
    a.estimator = parseOption<BoundEstimator>(flags.boundEstimator, "--bound-estimator");
    a.bvh = parseOption<BvhKind>(flags.bvh, "--bvh");
    a.traversal = parseOption<Traversal>(flags.bvhTraversal, "--bvh-traversal");
    a.bvhBuild = parseOption<BvhBuildMethod>(flags.bvhBuild, "--bvh-build");
    a.bvhLeafSize = flags.bvhLeafSize;
    if (flags.bounds == "auto") a.autoBounds = true;
    else if (!flags.bounds.empty()) a.bounds = parseOption<BoundKind>(flags.bounds, "--bounds");
    if (flags.boundThreshold > 0.0f) a.boundThreshold = flags.boundThreshold;
    return a;
}

void addCameraFlag(CLI::App& app, std::string& camera, const std::string& help) {
    app.add_option("--camera", camera, help)->check(nonEmptyFlag("a camera name"));
}

void addDeviceFlags(CLI::App& app, std::string& device, bool& validation) {
    app.add_option("--device", device, "Vulkan device: index or part of its name")->check(nonEmptyFlag("a device index or name"));
    app.add_flag("--validation", validation, "Enable the Khronos validation layer; any message fails the run");
}

} // namespace hart
