// `hart render`: one scene, one camera (or every camera, or an orbit), a PNG each and optionally a
// stats file.
#pragma once

#include <optional>
#include <string>

#include "util/cli_forward.h"

#include "options/shared_flags.h"

namespace hart {

// The most images one --orbit writes: an hour of video at 30 frames a second.
inline constexpr unsigned kMaxOrbitFrames = 108000;

struct RenderCommandOptions {
    std::string scenePath;
    std::string camera;     // empty: the scene's first camera; "all": every camera (render_shots.h)
    unsigned orbit = 0;     // --orbit N: N images around the scene from `camera`; 0: one image
    unsigned width = 0;     // 0: the scene's
    unsigned height = 0;
    std::string shading = "paper";
    std::string out;        // empty: <scene>_<camera>.png
    std::string stats;      // empty: no stats file
    bool legend = false;    // --legend: the steps colour bar below the image
    AccelerationFlags acceleration;   // --bounds, --bound-estimator, --bound-threshold, --bvh*, --path
    std::optional<float> relaxation;
    double motion = 0.0;               // --motion: the CSG leaves' amplitude; 0: still
    std::optional<double> time;        // --time: seconds into the motion (default 0)
    std::string device;
    bool validation = false;
    unsigned warmup = 1;    // untimed frames first: the first draw pays for the shader JIT
};

void addRenderCommand(CLI::App& app, RenderCommandOptions& options);

// Returns the process exit code; throws on errors (the caller prints them).
int runRenderCommand(const RenderCommandOptions& options);

} // namespace hart
