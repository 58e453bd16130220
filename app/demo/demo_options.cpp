#include "demo/demo_options.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "demo/demo_input.h"
#include "util/command_line.h"
#include "util/flag_checks.h"

namespace hart {
namespace {

std::uint32_t parseSide(std::string_view text) {
    std::uint32_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value == 0 || value > kMaxImageSide) return 0;
    return value;
}

// 0.05, not to_string's 0.050000.
std::string scaleText(float value) { return (std::ostringstream{} << value).str(); }

} // namespace

void addDemoOptions(CLI::App& app, DemoOptions& o) {
    app.add_option("scene", o.scenePath, "Scene file (JSON, see docs/scene-format.md); reloaded when it changes")->required();
    addCameraFlag(app, o.camera, "Named camera to start at (default: the scene's first)");
    app.add_option("--size", o.size, "Window size WxH, also the trace size at --scale 1 (default: the scene's image size)");
    app.add_option("--scale", o.scale, "Resolution scale: trace size = window size x this")
        ->check(floatFlag(kMinResolutionScale, kMaxResolutionScale, false, false, "a number in [" + scaleText(kMinResolutionScale) + ", " + scaleText(kMaxResolutionScale) + "]"))
        ->capture_default_str();
    app.add_option("--shading", o.shading, offeredHelp<DemoShading>())->check(oneOfFlag(offeredNames<DemoShading>()))->capture_default_str();
    addAccelerationFlags(app, o.acceleration);
    addMotionFlag(app, o.motion);
    addDeviceFlags(app, o.device, o.validation);
    CLI::Option* frames = app.add_option("--frames", o.frames, "Exit (status 0) after this many frames (default: when the window closes)")
                              ->check(CLI::Range(1u, 100'000'000u));
    CLI::Option* seconds = app.add_option("--seconds", o.seconds, "Exit (status 0) after this many seconds of frames")
                               ->check(floatFlag(0.0, kMaxFlagFloat, true, false, "a number > 0"));
    app.add_option("--orbit", o.orbit,
                   "Fly N frames around the scene's bounds centre from --camera, the views of hart render --orbit N, then exit")
        ->check(CLI::Range(1u, 100'000'000u))->excludes(frames)->excludes(seconds);
    app.add_option("--record", o.record,
                   "Save every frame's trace (no overlay) as <stem>_0000.png, <stem>_0001.png ... for a PNG name <stem>.png; "
                   "key O starts and stops recording too")
        ->check(nonEmptyFlag("a file name"));
    app.add_option("--screenshot", o.screenshot, "With --frames or --seconds: save the last frame's trace (no overlay) to this PNG");
    app.add_flag("--hidden", o.hidden, "Do not show the window (with --frames or --seconds)");
    app.footer(keyHelpText() +
               "\nThe overlay shows the scene (objects, BVH nodes, build times), the GPU time of each trace\n"
               "(timestamp queries) as a scrolling graph, and the controls: camera, shading, bounds, BVH,\n"
               "traversal, resolution scale, hit epsilon, max steps, and a CSG scene's motion amplitude.\n"
               "When the scene file changes it is "
               "reloaded; a bad edit is shown in the overlay and the last good scene stays.");
}

DemoSettings demoSettings(const DemoOptions& o) {
    DemoSettings s;
    s.acceleration = parseAccelerationFlags(o.acceleration);
    s.shading = parseOption<DemoShading>(o.shading, "--shading");
    if (o.acceleration.path != "auto") s.path = parseOption<TracePath>(o.acceleration.path, "--path");
    s.resolutionScale = o.scale;
    s.motion = static_cast<float>(o.motion);
    return s;
}

WindowSize windowSize(const DemoOptions& o, const Scene& scene) {
    if (o.size.empty()) return {scene.width, scene.height};
    const std::size_t x = o.size.find('x');
    const WindowSize size = x == std::string::npos
                                ? WindowSize{}
                                : WindowSize{parseSide(std::string_view(o.size).substr(0, x)), parseSide(std::string_view(o.size).substr(x + 1))};
    if (size.width == 0 || size.height == 0) {
        throw UsageError("--size " + o.size + ": expected WxH, each side 1.." + std::to_string(kMaxImageSide) + " (e.g. 320x180)");
    }
    return size;
}

std::size_t startCameraIndex(const DemoOptions& o, const Scene& scene) { return scene.cameraIndex(o.camera, o.scenePath); }

CalibrationShot calibrationShot(const DemoOptions& o, const Scene& scene) {
    const WindowSize window = windowSize(o, scene);
    const auto scaled = [&](std::uint32_t side) { return std::max(1u, static_cast<std::uint32_t>(static_cast<float>(side) * o.scale + 0.5f)); };
    return {.camera = scene.cameras[startCameraIndex(o, scene)], .width = scaled(window.width), .height = scaled(window.height)};
}

namespace {

// An image name the demo writes at the end or as it goes: a PNG in a folder that is there.
void checkPngName(const char* flag, const std::string& name) {
    const std::filesystem::path path(name);
    if (path.extension() != ".png") throw UsageError(std::string(flag) + " " + name + ": expected a .png file name");
    const std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    if (!std::filesystem::is_directory(dir)) throw UsageError(std::string(flag) + " " + name + ": no such directory " + dir.string());
}

} // namespace

void checkRunFlags(const DemoOptions& o) {
    const bool limited = o.frames > 0 || o.seconds > 0.0 || o.orbit > 0;
    if (!o.screenshot.empty()) {
        if (!limited) throw UsageError("--screenshot " + o.screenshot + ": needs --frames, --seconds or --orbit (the P key saves screenshots otherwise)");
        checkPngName("--screenshot", o.screenshot);
    }
    if (!o.record.empty()) checkPngName("--record", o.record);
    if (o.hidden && !limited) throw UsageError("--hidden: needs --frames, --seconds or --orbit, or nothing could close the window");
}

} // namespace hart
