// Loads and prepares scenes off the frame path: reading a big file, estimating numerical bounds
// and building a BVH can take seconds. One worker thread with a Vulkan device of its own
// (numerical bounds ask a device, and the frame's queue and command pool are not shared across
// threads). Requests made while it works are merged: the newest settings win, a reload is kept.
// A new motion amplitude is a preparation too: bounds and pruning grids are built for the reach.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gpu/gpu_context.h"
#include "scene/scene.h"
#include "render/scene_setup.h"

namespace hart {

// The view --bounds auto calibrates for (render/auto_bounds.h): the start camera at the start
// trace size, for the first preparation and every one after, so a reload keeps the same rule.
struct CalibrationShot {
    Camera camera;
    std::uint32_t width = 0;
    std::uint32_t height = 0;

    CalibrationView view() const { return {.camera = &camera, .width = width, .height = height}; }
};

struct SceneUpdate {
    std::unique_ptr<PreparedScene> prepared; // null when nothing new was prepared
    AccelerationOptions acceleration;        // what the newest good preparation used
    std::string error;                       // one line, empty when all went well
    bool reloaded = false;                   // the file was read again and is good
    double ms = 0.0;                         // loading and preparing, wall time
};

class SceneBuilder {
public:
    // source, acceleration: the scene the frame shows now, as loaded and as prepared with.
    // gpuOptions: for the worker's own device (no window), created on first need.
    SceneBuilder(std::filesystem::path path, Scene source, const AccelerationOptions& acceleration, GpuContextOptions gpuOptions,
                 CalibrationShot calibration);
    ~SceneBuilder(); // waits for the job in progress
    SceneBuilder(const SceneBuilder&) = delete;
    SceneBuilder& operator=(const SceneBuilder&) = delete;

    void reload();                                    // read the file again and prepare it
    void prepare(const AccelerationOptions& options); // prepare the last good scene with these options
    // Prepare the last good scene with its CSG leaves moving up to amplitude (0: still), as
    // --motion does; a scene without groups is refused with --motion's line.
    void setMotion(double amplitude);

    std::optional<SceneUpdate> takeUpdate();          // the newest finished job's outcome, once
    bool busy() const;
    std::uint32_t validationMessages() const { return workerValidationMessages.load(); }

private:
    void run();
    SceneUpdate work(bool reloadFile, std::optional<AccelerationOptions> options, std::optional<double> motion);

    const std::filesystem::path path;
    const GpuContextOptions gpuOptions;
    const CalibrationShot calibration;
    // The worker's alone:
    Scene source;
    AccelerationOptions prepared;
    std::unique_ptr<GpuContext> gpu;
    // Shared, under mutex:
    mutable std::mutex mutex;
    std::condition_variable wake;
    bool pendingReload = false;
    std::optional<AccelerationOptions> pendingOptions;
    std::optional<double> pendingMotion;
    bool working = false;
    bool stopping = false;
    std::optional<SceneUpdate> update;
    std::atomic<std::uint32_t> workerValidationMessages{0};
    std::thread worker; // last: starts after everything it uses
};

} // namespace hart
