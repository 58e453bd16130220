// `hart render`: one scene, one camera, one PNG and optionally a stats file.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace hart {

struct RenderCommandOptions {
    std::string scenePath;
    std::string camera;     // empty: the scene's first camera
    unsigned width = 0;     // 0: the scene's
    unsigned height = 0;
    std::string shading = "paper";
    std::string out;        // empty: <scene>_<camera>.png
    std::string stats;      // empty: no stats file
    std::string bounds;               // empty: each object's own; else none, sphere or box for all
    std::string boundEstimator = "auto";
    float boundThreshold = 0.0f;      // 0: the scene's
    std::string bvh = "none";
    std::string bvhTraversal = "pruned";
    std::string path = "fragment";
    std::optional<float> relaxation;
    std::string bvhBuild = "binned";
    unsigned bvhLeafSize = 0;         // 0: the build method's default
    std::string device;
    bool validation = false;
    unsigned warmup = 1;    // untimed frames first: the first draw pays for the shader JIT
};

void addRenderCommand(CLI::App& app, RenderCommandOptions& options);

// Returns the process exit code; throws on errors (the caller prints them).
int runRenderCommand(const RenderCommandOptions& options);

} // namespace hart
