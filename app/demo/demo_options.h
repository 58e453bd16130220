// hart-demo's command line: the scene, window and headless-run flags, and the same acceleration
// flags as hart render. Everything a user can get wrong is refused before a window opens.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "util/cli_forward.h"

#include "demo/demo_settings.h"
#include "demo/scene_builder.h"
#include "scene/scene.h"
#include "options/shared_flags.h"

namespace hart {

struct DemoOptions {
    std::string scenePath;
    std::string camera;           // empty: the scene's first
    std::string size;             // WxH; empty: the scene's image size
    float scale = 1.0f;           // resolution scale
    std::string shading = "paper";
    AccelerationFlags acceleration;   // --bounds, --bound-estimator, --bound-threshold, --bvh*, --path
    double motion = 0.0;          // --motion: the CSG leaves' amplitude, on the wall clock; 0: still
    std::string device;
    bool validation = false;
    unsigned frames = 0;          // 0: until the window closes
    double seconds = 0.0;         // 0: no time limit
    std::string screenshot;       // with frames or seconds: the last frame's trace, as PNG
    unsigned orbit = 0;           // fly N frames around the scene from `camera` (as hart render --orbit), then exit
    std::string record;           // every frame's trace as <stem>_0000.png ... (util/file_name.h)
    bool hidden = false;
};

void addDemoOptions(CLI::App& app, DemoOptions& options);

struct WindowSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

// What the flags mean for this scene; each throws std::runtime_error naming the flag.
DemoSettings demoSettings(const DemoOptions& options);
WindowSize windowSize(const DemoOptions& options, const Scene& scene);
std::size_t startCameraIndex(const DemoOptions& options, const Scene& scene);
// What --bounds auto calibrates for: the start camera at the start trace size (window x --scale).
CalibrationShot calibrationShot(const DemoOptions& options, const Scene& scene);
void checkRunFlags(const DemoOptions& options); // --screenshot, --hidden and the limits that make them sensible

} // namespace hart
