#include "options/shared_flags.h"

#include <stdexcept>

#include <CLI/CLI.hpp>

#include "util/command_line.h"
#include "util/flag_checks.h"

namespace hart {

namespace {

// The BVH and traversal --accel gives where the flag is left out. Auto: ray-versus-bound culling
// under a box BVH was the fastest configuration in every paper case and on every scaling wall
// measured on lavapipe (docs/results.md, "Fastest by default"); it needs no per-step early out.
const char* presetBvh(AccelPreset preset) { return preset == AccelPreset::Auto ? "box" : "none"; }
const char* presetTraversal(AccelPreset preset) { return preset == AccelPreset::Auto ? "ray" : "pruned"; }

} // namespace

void addAccelerationFlags(CLI::App& app, AccelerationFlags& f) {
    app.add_option("--accel", f.accel,
                   "What the acceleration flags left out mean: " + offeredHelp<AccelPreset>())
        ->check(oneOfFlag(offeredNames<AccelPreset>()))->capture_default_str();
    app.add_option("--bounds", f.bounds,
                   "Early-out bound for every object: " + offeredList<BoundKind>() +
                       ", or auto (per primitive type, by a cost model on small counting renders of this view) (default: each object's)")
        ->check(oneOfFlag(offeredNames<BoundKind>({"auto"})));
    app.add_option("--bound-estimator", f.boundEstimator, offeredHelp<BoundEstimator>())
        ->check(oneOfFlag(offeredNames<BoundEstimator>()))->capture_default_str();
    app.add_option("--bound-threshold", f.boundThreshold, "Early-out threshold (default: the scene's, 0.001)")
        ->check(floatFlag(0.0, kMaxFlagFloat, true, false, "a number > 0"));
    app.add_option("--bvh", f.bvh, "Scene BVH node bounds: " + offeredHelp<BvhKind>() + " (default: by --accel: auto box, paper none)")
        ->check(oneOfFlag(offeredNames<BvhKind>()));
    app.add_option("--bvh-traversal", f.bvhTraversal, offeredHelp<Traversal>() + " (default: by --accel: auto ray, paper pruned)")
        ->check(oneOfFlag(offeredNames<Traversal>()));
    app.add_option("--bvh-build", f.bvhBuild, offeredHelp<BvhBuildMethod>() + " (default: binned)")->check(oneOfFlag(offeredNames<BvhBuildMethod>()));
    app.add_option("--bvh-leaf-size", f.bvhLeafSize, "Most objects per BVH leaf (default: binned 4, paper 1)")->check(CLI::Range(1u, 64u));
    app.add_option("--csg-pruning", f.csgPruning, offeredHelp<CsgPruning>())
        ->check(oneOfFlag(offeredNames<CsgPruning>()))->capture_default_str();
    addCsgCellsFlag(app, f.csgCells);
    app.add_option("--path", f.path,
                   "Trace pipeline: auto (tiled for --bvh-traversal ray with 4 or more objects; else fragment), " +
                       offeredHelp<TracePath>())
        ->check(oneOfFlag(offeredNames<TracePath>({"auto"})))->capture_default_str();
}

AccelerationOptions parseAccelerationFlags(const AccelerationFlags& flags) {
    AccelerationOptions a;
    const AccelPreset preset = parseOption<AccelPreset>(flags.accel, "--accel");
    a.estimator = parseOption<BoundEstimator>(flags.boundEstimator, "--bound-estimator");
    a.bvh = parseOption<BvhKind>(flags.bvh.empty() ? presetBvh(preset) : flags.bvh, "--bvh");
    a.traversal = parseOption<Traversal>(flags.bvhTraversal.empty() ? presetTraversal(preset) : flags.bvhTraversal, "--bvh-traversal");
    a.bvhBuild = flags.bvhBuild.empty() ? BvhBuildMethod::BinnedSah : parseOption<BvhBuildMethod>(flags.bvhBuild, "--bvh-build");
    a.bvhLeafSize = flags.bvhLeafSize;
    a.csgPruning = parseOption<CsgPruning>(flags.csgPruning, "--csg-pruning");
    if (flags.csgCells) {
        if (a.csgPruning == CsgPruning::None) {
            throw UsageError("--csg-cells " + std::to_string(flags.csgCells) + ": sizes the pruning grids, and there are none (--csg-pruning none)");
        }
        a.csgGridCells = flags.csgCells;
    }
    // A build flag without a BVH would be accepted and do nothing.
    if (a.bvh == BvhKind::None && !flags.bvhBuild.empty()) {
        throw UsageError("--bvh-build " + flags.bvhBuild + ": builds a BVH, and there is none (--bvh none" +
                                 (flags.bvh.empty() ? " by --accel " + flags.accel : std::string()) + "); add --bvh sphere or box");
    }
    if (a.bvh == BvhKind::None && flags.bvhLeafSize) {
        throw UsageError("--bvh-leaf-size " + std::to_string(flags.bvhLeafSize) + ": sizes a BVH's leaves, and there is none (--bvh none" +
                                 (flags.bvh.empty() ? " by --accel " + flags.accel : std::string()) + "); add --bvh sphere or box");
    }
    if (flags.bounds == "auto") a.autoBounds = true;
    else if (!flags.bounds.empty()) a.bounds = parseOption<BoundKind>(flags.bounds, "--bounds");
    if (flags.boundThreshold > 0.0f) a.boundThreshold = flags.boundThreshold;
    a.bvhByPreset = flags.bvh.empty() && flags.bvhBuild.empty() && flags.bvhLeafSize == 0 && a.bvh != BvhKind::None;
    return a;
}

std::string accelerationChoice(const AccelerationFlags& flags) {
    const AccelPreset preset = parseOption<AccelPreset>(flags.accel, "--accel");
    std::string filled;
    if (flags.bvh.empty()) filled += std::string("bvh ") + presetBvh(preset);
    if (flags.bvhTraversal.empty()) filled += std::string(filled.empty() ? "" : ", ") + "bvh-traversal " + presetTraversal(preset);
    return filled.empty() ? "" : "--accel " + flags.accel + ": " + filled;
}

void addCameraFlag(CLI::App& app, std::string& camera, const std::string& help) {
    app.add_option("--camera", camera, help)->check(nonEmptyFlag("a camera name"));
}

void addCsgCellsFlag(CLI::App& app, unsigned& cells) {
    app.add_option("--csg-cells", cells,
                   "Cells of each CSG group's pruning grid, about, before the busiest are split 4x4x4: more cells, fewer primitives "
                   "per step and a longer build (default " + std::to_string(kCsgGridCellsDefault) + ")")
        ->check(CLI::Range(1u, kCsgGridCellsMax));
}

void addMotionFlag(CLI::App& app, double& amplitude) {
    app.add_option("--motion", amplitude,
                   "Move every primitive inside a CSG group, each along its own direction, up to A world units from where the file puts it, "
                   "once every 2 s (a scene that changes every frame); 0: still")
        ->check(floatFlag(0.0, kMaxFlagFloat, false, false, "a distance >= 0 in world units"))
        ->capture_default_str();
}

void addDeviceFlags(CLI::App& app, std::string& device, bool& validation) {
    app.add_option("--device", device, "Vulkan device: index or part of its name")->check(nonEmptyFlag("a device index or name"));
    app.add_flag("--validation", validation, "Enable the Khronos validation layer; any message fails the run");
}

} // namespace hart
