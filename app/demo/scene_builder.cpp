#include "demo/scene_builder.h"

#include <chrono>
#include <exception>
#include <utility>

#include "demo/demo_settings.h"
#include "scene/scene_json.h"

namespace hart {

SceneBuilder::SceneBuilder(std::filesystem::path scenePath, Scene initial, const AccelerationOptions& acceleration,
                           GpuContextOptions options, CalibrationShot calibrationShot)
    : path(std::move(scenePath)), gpuOptions(std::move(options)), calibration(std::move(calibrationShot)), source(std::move(initial)),
      prepared(acceleration),
      worker([this] { run(); }) {}

SceneBuilder::~SceneBuilder() {
    {
        const std::lock_guard lock(mutex);
        stopping = true;
    }
    wake.notify_one();
    worker.join();
}

void SceneBuilder::reload() {
    {
        const std::lock_guard lock(mutex);
        pendingReload = true;
    }
    wake.notify_one();
}

void SceneBuilder::prepare(const AccelerationOptions& options) {
    {
        const std::lock_guard lock(mutex);
        pendingOptions = options;
    }
    wake.notify_one();
}

void SceneBuilder::setMotion(double amplitude) {
    {
        const std::lock_guard lock(mutex);
        pendingMotion = amplitude;
    }
    wake.notify_one();
}

std::optional<SceneUpdate> SceneBuilder::takeUpdate() {
    const std::lock_guard lock(mutex);
    return std::exchange(update, std::nullopt);
}

bool SceneBuilder::busy() const {
    const std::lock_guard lock(mutex);
    return working || pendingReload || pendingOptions || pendingMotion;
}

void SceneBuilder::run() {
    std::unique_lock lock(mutex);
    while (true) {
        wake.wait(lock, [this] { return stopping || pendingReload || pendingOptions || pendingMotion; });
        if (stopping) return;
        const bool reloadFile = std::exchange(pendingReload, false);
        const std::optional<AccelerationOptions> options = std::exchange(pendingOptions, std::nullopt);
        const std::optional<double> motion = std::exchange(pendingMotion, std::nullopt);
        working = true;
        lock.unlock();
        SceneUpdate result = work(reloadFile, options, motion);
        lock.lock();
        working = false;
        if (update) { // not taken yet: merge, the newer outcome winning
            if (!result.prepared) result.prepared = std::move(update->prepared);
            result.reloaded = result.reloaded || update->reloaded;
            if (result.error.empty() && !result.reloaded) result.error = update->error;
        }
        update = std::move(result);
    }
}

SceneUpdate SceneBuilder::work(bool reloadFile, std::optional<AccelerationOptions> options, std::optional<double> motion) {
    const auto start = std::chrono::steady_clock::now();
    SceneUpdate result;
    bool sourceChanged = false;
    if (reloadFile) {
        try {
            Scene fresh = loadScene(path);
            setSceneMotion(fresh, source.motion.amplitude, path.string()); // the edited file keeps moving
            source = std::move(fresh);
            sourceChanged = true;
            result.reloaded = true;
        } catch (const std::exception& e) {
            result.error = e.what();
        }
    }
    if (motion && static_cast<float>(*motion) != source.motion.amplitude) {
        try {
            setSceneMotion(source, *motion, path.string());
            sourceChanged = true;
        } catch (const std::exception& e) {
            result.error = e.what();
        }
    }
    const AccelerationOptions wanted = options.value_or(prepared);
    if (sourceChanged || needsPrepare(wanted, prepared)) {
        try {
            if (!gpu) gpu = std::make_unique<GpuContext>(gpuOptions);
            result.prepared = std::make_unique<PreparedScene>(prepareScene(source, wanted, *gpu, calibration.view()));
            prepared = wanted;
        } catch (const std::exception& e) {
            result.error = e.what();
            result.reloaded = false; // good file, unusable settings: nothing new is shown
        }
        if (gpu) workerValidationMessages.store(gpu->validationMessages());
    }
    result.acceleration = prepared;
    result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

} // namespace hart
