#include "demo/demo_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "demo/camera_controller.h"
#include "measure/cost_heatmap.h"
#include "demo/demo_input.h"
#include "demo/file_watch.h"
#include "demo/frame_presenter.h"
#include "util/file_name.h"
#include "util/image_io.h"
#include "demo/overlay.h"
#include "demo/overlay_panel.h"
#include "render/camera_orbit.h"
#include "render/renderer.h"
#include "demo/scene_builder.h"
#include "scene/scene_json.h"
#include "demo/uploaded_image.h"
#include "demo/window.h"

namespace hart {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kReloadPoll = std::chrono::milliseconds(250);

// SIGINT and SIGTERM close the window like Esc, so the device is torn down cleanly.
volatile std::sig_atomic_t closeSignalled = 0;
void onCloseSignal(int) { closeSignalled = 1; }

// A prepared scene and its renderer, which keeps a reference to the scene: never moved.
struct LiveScene {
    LiveScene(PreparedScene scene, const GpuContext& gpu)
        : prepared(std::move(scene)), fileMarch(prepared.scene.march),
          renderer(gpu, prepared.scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr, kTileListBudgetBytes, prepared.csgPruning),
          csgGridNotice(renderer.csgGridNotice()) {
        if (!csgGridNotice.empty()) {
            std::fprintf(stderr, "hart-demo: %s\n", csgGridNotice.c_str());
            std::fflush(stderr);
        }
    }
    LiveScene(const LiveScene&) = delete;
    LiveScene& operator=(const LiveScene&) = delete;

    PreparedScene prepared;
    MarchSettings fileMarch; // before the overlay's overrides
    Renderer renderer;
    std::string csgGridNotice; // Renderer::csgGridNotice, said once and shown in the overlay
};

// Declared last among the Vulkan users: waits for the last frame before any of them is destroyed,
// also when an exception leaves the loop.
struct IdleBeforeTeardown {
    explicit IdleBeforeTeardown(const GpuContext& context) : gpu(context) {}
    IdleBeforeTeardown(const IdleBeforeTeardown&) = delete;
    IdleBeforeTeardown& operator=(const IdleBeforeTeardown&) = delete;
    ~IdleBeforeTeardown() {
        try {
            gpu.device.waitIdle();
        } catch (...) { // a lost device: nothing left to wait for
        }
    }
    const GpuContext& gpu;
};

GpuContextOptions windowGpuOptions(const DemoOptions& o) {
    return {.deviceSelector = o.device, .validation = o.validation,
            .instanceExtensions = GlfwLibrary::requiredInstanceExtensions(),
            .deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME},
            .queueFamilyFilter = &GlfwLibrary::presentationSupport};
}

std::uint32_t scaledSide(std::uint32_t side, float scale) {
    const auto s = static_cast<std::uint32_t>(std::lround(static_cast<double>(side) * static_cast<double>(scale)));
    return std::clamp(s, 1u, kMaxImageSide);
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t mid = values.size() / 2;
    return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

class Demo {
public:
    Demo(const DemoOptions& options, Scene scene);
    int run();

private:
    void takeSceneUpdate();
    void goToCamera(std::size_t index);
    void applyKeys(const KeyActions& keys);
    PanelFacts panelFacts(vk::Extent2D window, vk::Extent2D trace) const;
    void saveScreenshot(const Rgba8Image& image);
    void toggleRecording();
    void recordFrame(const Rgba8Image& image);
    void printCamera();
    void reportError(const std::string& error);

    const DemoOptions& options;
    DemoSettings settings;
    GlfwLibrary glfw;
    GpuContext gpu;
    Window window;
    FramePresenter presenter;
    Overlay overlay;
    std::unique_ptr<LiveScene> live;
    UploadedImage heatmap;
    SceneBuilder builder;
    FileWatch watch;
    IdleBeforeTeardown idle{gpu};

    std::size_t cameraIndex = 0;
    std::string cameraName;
    CameraController controller;
    FrameTimeHistory gpuTimes;
    std::vector<double> allGpuMs;
    float framesPerSecond = 0.0f;
    bool showOverlay = true;
    std::string sceneError;
    std::string status;
    std::string cameraLine; // the last one printed
    double lastPrepareMs = 0.0;
    unsigned screenshotCount = 0;
    std::vector<Camera> orbit;    // --orbit: the camera of each frame
    std::string recordStem;       // recording while not empty: frames go to <stem>_<N>.png
    unsigned recordIndex = 0;     // the next frame's N
    unsigned recordTakes = 0;     // recordings started with the O key
};

Demo::Demo(const DemoOptions& o, Scene scene)
    : options(o), settings(demoSettings(o)), gpu(windowGpuOptions(o)),
      window(glfw, "hart-demo: " + scene.name, windowSize(o, scene).width, windowSize(o, scene).height, !o.hidden),
      presenter(gpu, window, window.createSurface(gpu.instance)),
      overlay(gpu, window, presenter.renderPass(), presenter.imageCount()),
      live(std::make_unique<LiveScene>(prepareScene(scene, settings.acceleration, gpu, calibrationShot(o, scene).view()), gpu)),
      heatmap(gpu),
      builder(o.scenePath, scene, settings.acceleration, {.deviceSelector = o.device, .validation = o.validation}, calibrationShot(o, scene)),
      watch(o.scenePath, kReloadPoll), cameraIndex(startCameraIndex(o, scene)), cameraName(scene.cameras[cameraIndex].name),
      controller(scene.cameras[cameraIndex], defaultPivotDistance(scene, scene.cameras[cameraIndex])) {
    if (const std::string warning = driverWarning(gpu.info); !warning.empty()) std::fprintf(stderr, "hart-demo: %s\n", warning.c_str());
    if (o.orbit > 0) orbit = orbitCameras(scene.cameras[cameraIndex], sceneBoundsCentre(scene), o.orbit);
    if (!o.record.empty()) recordStem = (std::filesystem::path(o.record).parent_path() / std::filesystem::path(o.record).stem()).string();
}

void Demo::reportError(const std::string& error) {
    if (error == sceneError) return; // once per distinct error
    sceneError = error;
    std::fprintf(stderr, "hart-demo: %s; keeping the last good scene\n", error.c_str());
    std::fflush(stderr);
}

void Demo::takeSceneUpdate() {
    std::optional<SceneUpdate> update = builder.takeUpdate();
    if (!update) return;
    lastPrepareMs = update->ms;
    // Settings that could not be prepared go back to what is shown (the traversal needs no preparation).
    if (!update->error.empty() && !builder.busy()) {
        const Traversal traversal = settings.acceleration.traversal;
        settings.acceleration = update->acceleration;
        settings.acceleration.traversal = traversal;
        settings.motion = live->prepared.scene.motion.amplitude;
    }
    if (update->reloaded) sceneError.clear();
    if (update->prepared) {
        gpu.device.waitIdle(); // the last frame may still read the old renderer's image
        try {
            live = std::make_unique<LiveScene>(std::move(*update->prepared), gpu);
        } catch (const std::exception& e) {
            update->error = e.what();
            update->reloaded = false;
        }
    }
    if (update->reloaded) {
        std::printf("hart-demo: reloaded %s: %zu objects\n", options.scenePath.c_str(), live->prepared.scene.objects.size());
        std::fflush(stdout);
    }
    if (!update->error.empty()) reportError(update->error);
    // An untouched view follows the file's edits of its camera.
    const std::vector<Camera>& cameras = live->prepared.scene.cameras;
    std::size_t index = 0;
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        if (cameras[i].name == cameraName) index = i;
    }
    if (!controller.moved()) goToCamera(index);
    else cameraIndex = std::min(cameraIndex, cameras.size() - 1);
}

void Demo::goToCamera(std::size_t index) {
    const Scene& scene = live->prepared.scene;
    cameraIndex = index % scene.cameras.size();
    const Camera& camera = scene.cameras[cameraIndex];
    cameraName = camera.name;
    controller = CameraController(camera, defaultPivotDistance(scene, camera));
}

void Demo::applyKeys(const KeyActions& keys) {
    const std::size_t count = live->prepared.scene.cameras.size();
    if (keys.nextCamera) goToCamera(cameraIndex + 1);
    if (keys.previousCamera) goToCamera(cameraIndex + count - 1);
    if (keys.resetCamera) goToCamera(cameraIndex);
    if (keys.printCamera) printCamera();
    if (keys.toggleOverlay) showOverlay = !showOverlay;
    if (keys.toggleRecording) toggleRecording();
    if (keys.quit) window.requestClose();
}

PanelFacts Demo::panelFacts(vk::Extent2D windowExtent, vk::Extent2D trace) const {
    PanelFacts facts;
    facts.scenePath = options.scenePath;
    facts.scene = &live->prepared;
    facts.csgGrid = &live->renderer.csgPruningStats();
    facts.csgGridMs = live->renderer.csgPruningMs();
    facts.csgGridNotice = live->csgGridNotice;
    facts.device = &gpu.info;
    facts.window = windowExtent;
    facts.trace = trace;
    facts.gpuTimes = &gpuTimes;
    facts.framesPerSecond = framesPerSecond;
    facts.camera = controller.moved() ? "free (from " + cameraName + ")" : cameraName;
    for (const Camera& c : live->prepared.scene.cameras) facts.cameraNames.push_back(c.name);
    facts.rebuilding = builder.busy();
    facts.lastPrepareMs = lastPrepareMs;
    facts.sceneError = sceneError;
    facts.status = status;
    facts.cameraLine = cameraLine;
    return facts;
}

// Bare, without "hart-demo: ", so that the line can be pasted into a scene file's cameras.
void Demo::printCamera() {
    cameraLine = sceneCameraLine(controller);
    std::printf("%s\n", cameraLine.c_str());
    std::fflush(stdout);
}

// O: start recording into <scene>_rec<take>_0000.png ..., or stop.
void Demo::toggleRecording() {
    if (!recordStem.empty()) {
        status = "recorded " + std::to_string(recordIndex) + " frames: " + sequenceFileName(recordStem, 0, 0) + " ...";
        recordStem.clear();
        return;
    }
    recordStem = fileNamePart(live->prepared.scene.name) + "_rec" + std::to_string(++recordTakes);
    recordIndex = 0;
}

void Demo::recordFrame(const Rgba8Image& image) {
    const std::string path = sequenceFileName(recordStem, recordIndex, static_cast<unsigned>(orbit.size()));
    try {
        writePng(path, image);
        ++recordIndex;
        status = "recording: " + path;
    } catch (const std::exception& e) { // a full disk stops the recording, not the demo
        status = std::string("recording stopped: ") + e.what();
        std::fprintf(stderr, "hart-demo: %s\n", status.c_str());
        recordStem.clear();
    }
}

void Demo::saveScreenshot(const Rgba8Image& image) {
    const std::string path = fileNamePart(live->prepared.scene.name) + "_shot_" + std::to_string(++screenshotCount) + ".png";
    try {
        writePng(path, image);
        status = "saved " + path;
    } catch (const std::exception& e) {
        status = e.what();
        std::fprintf(stderr, "hart-demo: %s\n", e.what());
    }
}

int Demo::run() {
    std::optional<Rgba8Image> lastImage; // for --screenshot
    unsigned frames = 0;
    std::optional<Clock::time_point> firstFrameEnd;
    const Clock::time_point started = Clock::now();
    Clock::time_point previousFrameEnd = Clock::now();
    vk::Extent2D shownExtent = window.framebufferSize();

    std::signal(SIGINT, onCloseSignal);
    std::signal(SIGTERM, onCloseSignal);
    bool reachedLastFrame = false;
    while (!window.shouldClose()) {
        GlfwLibrary::pollEvents();
        if (closeSignalled) break;
        if (watch.changed(Clock::now())) builder.reload();
        takeSceneUpdate();

        overlay.newFrame();
        const KeyActions keys = keyActions(window.takeKeyPresses());
        applyKeys(keys);
        const vk::Extent2D traceGuess{scaledSide(std::max(shownExtent.width, 1u), settings.resolutionScale),
                                      scaledSide(std::max(shownExtent.height, 1u), settings.resolutionScale)};
        PanelRequests requests;
        const AccelerationOptions before = settings.acceleration;
        if (showOverlay) requests = drawPanel(panelFacts(shownExtent, traceGuess), settings);
        if (requests.camera >= 0) goToCamera(static_cast<std::size_t>(requests.camera));
        if (requests.printCamera) printCamera();
        if (needsPrepare(before, settings.acceleration)) builder.prepare(settings.acceleration);
        if (requests.motion) builder.setMotion(settings.motion);
        applyCameraInput(controller, static_cast<float>(std::max(shownExtent.height, 1u)));

        const std::optional<vk::Extent2D> extent = presenter.beginFrame();
        if (!extent) { // minimized or resizing: keep reloading, draw nothing
            overlay.skip();
            GlfwLibrary::waitEvents(0.1);
            continue;
        }
        shownExtent = *extent;
        const std::uint32_t width = scaledSide(extent->width, settings.resolutionScale);
        const std::uint32_t height = scaledSide(extent->height, settings.resolutionScale);

        MarchSettings& march = live->prepared.scene.march;
        march.hitEpsilon = settings.hitEpsilon.value_or(live->fileMarch.hitEpsilon);
        march.maxSteps = settings.maxSteps.value_or(live->fileMarch.maxSteps);
        const auto elapsed = firstFrameEnd ? std::chrono::duration<double>(Clock::now() - *firstFrameEnd).count() : 0.0;
        const bool lastFrame = (options.frames > 0 && frames + 1 >= options.frames) || (options.seconds > 0.0 && elapsed >= options.seconds) ||
                               (!orbit.empty() && frames + 1 >= orbit.size());
        if (!orbit.empty()) controller = CameraController(orbit[frames], controller.pivotDistance());
        const bool screenshotKey = requests.screenshot || keys.screenshot;
        const bool wantImage = screenshotKey || (lastFrame && !options.screenshot.empty()) || !recordStem.empty();

        const bool heatmapShading = settings.shading == DemoShading::Evaluations;
        const bool hasBvh = live->prepared.bvh.has_value();
        const TracePath path = settings.path.value_or(chooseTracePath(gpu.info, settings.acceleration.traversal, live->prepared.scene.objects.size()));
        const TraceVariant variant = traceVariant(settings.shading, settings.acceleration.traversal, hasBvh, path);
        live->renderer.moveLeaves(std::chrono::duration<double>(Clock::now() - started).count()); // a moving scene's, on the wall clock
        FrameResult frame = live->renderer.render(controller.camera(), width, height, variant, wantImage && !heatmapShading);
        BlitSource source;
        if (heatmapShading) {
            frame.image = evaluationHeatmap(frame.costs, width, height);
            heatmap.upload(frame.image);
            source = heatmap.source();
        } else {
            static_assert(Renderer::kRenderedLayout == vk::ImageLayout::eTransferSrcOptimal, "BlitSource's layout");
            source = BlitSource{*live->renderer.renderedTarget()->image, {width, height},
                                vk::PipelineStageFlagBits2::eColorAttachmentOutput | vk::PipelineStageFlagBits2::eCopy,
                                vk::AccessFlagBits2::eColorAttachmentWrite};
        }
        presenter.endFrame(source, [&](vk::CommandBuffer cmd) { overlay.record(cmd); });

        ++frames;
        const Clock::time_point now = Clock::now();
        const float instant = 1.0f / std::max(std::chrono::duration<float>(now - previousFrameEnd).count(), 1e-6f);
        framesPerSecond = framesPerSecond == 0.0f ? instant : 0.9f * framesPerSecond + 0.1f * instant;
        previousFrameEnd = now;
        if (!firstFrameEnd) {
            firstFrameEnd = now;
            std::printf("hart-demo: %s: %zu objects, window %ux%u, trace %ux%u on %s\n", options.scenePath.c_str(),
                        live->prepared.scene.objects.size(), extent->width, extent->height, width, height, gpu.info.name.c_str());
            std::fflush(stdout);
        } else { // the first frame pays for the shader JIT
            allGpuMs.push_back(frame.gpuMs);
            gpuTimes.push(static_cast<float>(frame.gpuMs));
        }
        if (screenshotKey) saveScreenshot(frame.image);
        if (!recordStem.empty()) recordFrame(frame.image);
        if (lastFrame) {
            if (!options.screenshot.empty()) lastImage = std::move(frame.image);
            reachedLastFrame = true;
            break;
        }
    }
    gpu.device.waitIdle();

    const double seconds = firstFrameEnd ? std::chrono::duration<double>(previousFrameEnd - *firstFrameEnd).count() : 0.0;
    std::printf("hart-demo: %u frames, %.1f fps after the first, GPU trace median %.2f ms\n", frames,
                seconds > 0.0 ? static_cast<double>(frames - 1) / seconds : 0.0, median(allGpuMs));
    std::fflush(stdout);
    const std::uint32_t messages = gpu.validationMessages() + builder.validationMessages();
    if (messages > 0) throw std::runtime_error(std::to_string(messages) + " validation message(s), see above; nothing written");
    if (!options.screenshot.empty()) {
        if (!reachedLastFrame) throw std::runtime_error("closed before the last frame; " + options.screenshot + " not written");
        writePng(options.screenshot, *lastImage);
    }
    return 0;
}

} // namespace

int runDemo(const DemoOptions& options) {
    // Everything the flags and the file can get wrong fails here, before a window opens.
    Scene scene = loadScene(options.scenePath);
    setSceneMotion(scene, options.motion, options.scenePath);
    checkCsgCellsFlag(scene, options.acceleration.csgCells, options.scenePath);
    demoSettings(options);
    windowSize(options, scene);
    startCameraIndex(options, scene);
    checkRunFlags(options);
    Demo demo(options, std::move(scene));
    return demo.run();
}

} // namespace hart
