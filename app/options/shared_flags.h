// The flags hart render and hart-demo share, defined once: the acceleration (bounds, estimator,
// threshold, BVH, traversal, build, leaf size, trace path, CSG pruning) and the camera and device choice.
// Values and help come from option_values.h; every flag refuses what it cannot use.
#pragma once

#include <string>

#include "util/cli_forward.h"

#include "options/acceleration_options.h"

namespace hart {

// The acceleration flags as typed. An empty --bvh or --bvh-traversal is one the user left out:
// --accel fills it in.
struct AccelerationFlags {
    std::string accel = "auto";       // --accel: an AccelPreset
    std::string bounds;               // --bounds (a BoundKind or auto); empty: each object's own
    std::string boundEstimator = "auto";
    float boundThreshold = 0.0f;      // --bound-threshold; 0: the scene's
    std::string bvh;
    std::string bvhTraversal;
    std::string bvhBuild;             // empty: binned
    unsigned bvhLeafSize = 0;         // --bvh-leaf-size; 0: the build method's default
    std::string path = "auto";        // --path: a TracePath or auto (render/trace_pipeline.h chooses)
    std::string csgPruning = "grid";  // --csg-pruning: a CsgPruning
    unsigned csgCells = 0;            // --csg-cells; 0: kCsgGridCellsDefault
};

void addAccelerationFlags(CLI::App& app, AccelerationFlags& flags);

// Throws std::runtime_error naming the flag and what it expects. The trace path stays a name:
// "auto" is resolved against the scene and the device (render/trace_pipeline.h).
AccelerationOptions parseAccelerationFlags(const AccelerationFlags& flags);

// What --accel chose, in words: "--accel auto: bvh box, bvh-traversal ray" for the flags it filled
// in, "" when the user gave them all.
std::string accelerationChoice(const AccelerationFlags& flags);

// --camera NAME (empty refused: it would silently mean the first camera); `help` says what it does.
void addCameraFlag(CLI::App& app, std::string& camera, const std::string& help);

// --csg-cells N (1 to kCsgGridCellsMax): the cells of each CSG group's pruning grid, about; 0,
// left out, the default.
void addCsgCellsFlag(CLI::App& app, unsigned& cells);

// --motion A: the scene's CSG leaves move, each up to A world units from where the file puts
// them (SceneMotion); 0, the default, keeps it still.
void addMotionFlag(CLI::App& app, double& amplitude);

// --device (an index or part of its name; empty refused: it would silently mean the default
// device) and --validation.
void addDeviceFlags(CLI::App& app, std::string& device, bool& validation);

} // namespace hart
