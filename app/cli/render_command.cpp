#include "cli/render_command.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include "util/atomic_file.h"
#include "util/build_info.h"
#include "util/command_line.h"
#include "util/file_name.h"
#include "measure/color_legend.h"
#include "measure/cost_summary.h"
#include "util/flag_checks.h"
#include "gpu/gpu_context.h"
#include "util/image_io.h"
#include "util/slow_step.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "render/scene_setup.h"
#include "cli/csg_pruning_json.h"
#include "cli/render_shots.h"

namespace hart {
namespace {

// "--stats -": the statistics on stdout, for a pipe, and the success line on stderr.
constexpr const char* kStdout = "-";

// A file goes into a folder that is there: a mistyped folder is a mistake to report, not one to
// create.
void checkFolderExists(const char* flag, const std::filesystem::path& file) {
    const std::filesystem::path folder = file.parent_path();
    std::error_code error;
    if (!folder.empty() && !std::filesystem::is_directory(folder, error)) {
        throw UsageError(std::string(flag) + " " + file.string() + ": no folder " + folder.string() + " (create it first)");
    }
}

// The image must be a PNG in a folder that exists, and neither output may be the scene or the
// other output: each would be replaced by what is written last.
void checkOutputPaths(const RenderCommandOptions& o, const std::filesystem::path& out) {
    checkPngOutputName("--out", out);
    checkFolderExists("--out", out);
    if (sameFile(out, o.scenePath)) throw UsageError("--out " + out.string() + ": is the scene file; expected another file name");
    if (o.stats.empty() || o.stats == kStdout) return;
    checkFolderExists("--stats", o.stats);
    if (sameFile(o.stats, o.scenePath)) throw UsageError("--stats " + o.stats + ": is the scene file; expected another file name");
    if (sameFile(o.stats, out)) throw UsageError("--stats " + o.stats + ": is also the image (--out); expected another file name");
}

nlohmann::json deviceJson(const DeviceInfo& info) {
    return {{"device", info.name}, {"driver", info.driver}, {"vulkan_api", info.apiVersion}};
}

// The BVH that ran: none where prepareScene left --accel auto's out.
const char* bvhThatRan(const AccelerationOptions& acceleration, const PreparedScene& prepared) {
    return prepared.bvh ? optionName(acceleration.bvh) : optionName(BvhKind::None);
}

// What --accel chose, in words, and where the scene made it leave out its BVH.
std::string choiceText(const RenderCommandOptions& o, const PreparedScene& prepared) {
    std::string choice = accelerationChoice(o.acceleration);
    if (prepared.bvhLeftOut) {
        const std::size_t n = prepared.scene.objects.size();
        choice += "; no BVH: " + std::to_string(n) + (n == 1 ? " object fits" : " objects fit") + " one leaf";
    }
    return choice;
}

// One frame's --stats: what the counting pass counted, and what made the frame.
nlohmann::json frameStatsJson(const RenderCommandOptions& o, const Scene& scene, const PreparedScene& prepared,
                              const AccelerationOptions& acceleration, TracePath path, const DeviceInfo& device, const Camera& camera,
                              const FrameResult& counted, const FrameResult& timed, std::uint32_t width, std::uint32_t height) {
    nlohmann::json stats = toJson(summarizeCosts(counted.costs, width));
    stats.update(deviceJson(device));
    stats["scene"] = scene.name;
    stats["camera"] = camera.name;
    stats["width"] = width;
    stats["height"] = height;
    stats["shading"] = o.shading;
    stats["objects"] = scene.objects.size();
    stats["bounds"] = o.acceleration.bounds.empty() ? "scene" : o.acceleration.bounds;
    stats["bound_estimator"] = o.acceleration.boundEstimator;
    stats["bound_threshold"] = prepared.scene.march.boundThreshold;
    stats["relaxation"] = prepared.scene.march.relaxation;
    stats["bounds_ms"] = prepared.boundsMs;
    if (prepared.autoBounds) {
        stats["auto_bounds"] = toJson(*prepared.autoBounds);
        stats["auto_bounds_ms"] = prepared.autoBoundsMs;
    }
    stats["bvh"] = bvhThatRan(acceleration, prepared);
    stats["accel"] = o.acceleration.accel;
    stats["accel_choice"] = choiceText(o, prepared); // the flags --accel filled in, and why; "" when none
    stats["bvh_traversal"] = optionName(prepared.traversal);
    stats["path"] = optionName(path); // what ran; path_requested says whether auto chose it
    stats["path_requested"] = o.acceleration.path;
    if (prepared.bvh) {
        stats["bvh_build"] = optionName(acceleration.bvhBuild);
        stats["bvh_build_ms"] = prepared.bvh->buildMs;
        stats["bvh_nodes"] = prepared.bvh->nodes.size();
        stats["bvh_leaves"] = prepared.bvh->leafCount;
        stats["bvh_depth"] = prepared.bvh->depth;
    }
    stats["gpu_ms"] = timed.gpuMs;
    stats["wall_ms"] = timed.wallMs;
    stats["hart_version"] = HART_VERSION;
    stats["hart_commit"] = gitCommit();
    return stats;
}

} // namespace

void addRenderCommand(CLI::App& app, RenderCommandOptions& o) {
    CLI::App* render = app.add_subcommand("render", "Render one scene from one camera to a PNG");
    render->add_option("scene", o.scenePath, "Scene file (JSON, see docs/scene-format.md)")->required();
    addCameraFlag(*render, o.camera, "Named camera, or all: one image per camera, <out stem>_<camera>.png (default: the scene's first)");
    render->add_option("--orbit", o.orbit,
                       "N images circling the scene's bounds centre from --camera, for a video: <out stem>_0000.png ... (default: "
                       "<scene>_<camera>_orbit_0000.png ...)")
        ->check(CLI::Range(1u, kMaxOrbitFrames));
    render->add_option("--width", o.width, "Image width (default: the scene's)")->check(CLI::Range(1u, unsigned{kMaxImageSide}));
    render->add_option("--height", o.height, "Image height (default: the scene's)")->check(CLI::Range(1u, unsigned{kMaxImageSide}));
    render->add_option("--shading", o.shading, offeredHelp<Shading>())->check(oneOfFlag(offeredNames<Shading>()))->capture_default_str();
    render->add_option("--out", o.out, "Output PNG (default: <scene>_<camera>.png)")->check(nonEmptyFlag("a file name"));
    render->add_flag("--legend", o.legend, "With --shading steps: add a colour bar of march steps in a strip below the image");
    render->add_option("--stats", o.stats, "Write per-frame statistics (JSON), counted on the device; - for stdout")->check(nonEmptyFlag("a file name"));
    addAccelerationFlags(*render, o.acceleration);
    render->add_option("--relaxation", o.relaxation,
                       "Over-relaxed sphere tracing: steps of (1 + W) d, in [0, 1) (default: the scene's, 0); not with --bvh-traversal ray")
        ->check(floatFlag(0.0, 1.0, false, true, "a number in [0, 1)"));
    addMotionFlag(*render, o.motion);
    render->add_option("--time", o.time, "With --motion: the seconds into the motion the image shows (default 0)")
        ->check(floatFlag(-kMaxFlagFloat, kMaxFlagFloat, false, false, "a number of seconds"));
    addDeviceFlags(*render, o.device, o.validation);
    render->add_option("--warmup", o.warmup, "Untimed frames before the timed one")->check(CLI::Range(0u, 1000u))->capture_default_str();
}

namespace {

// The scene file, with a progress line if it takes more than about a second (10^6 objects do).
Scene loadSceneNoticed(const std::string& path, double& loadMs) {
    const SlowStepNotice notice("hart", "loading " + path);
    Scene scene = loadScene(path);
    loadMs = notice.elapsedMs();
    return scene;
}

} // namespace

int runRenderCommand(const RenderCommandOptions& o) {
    double loadMs = 0.0;
    Scene scene = loadSceneNoticed(o.scenePath, loadMs);
    setSceneMotion(scene, o.motion, o.scenePath);
    checkCsgCellsFlag(scene, o.acceleration.csgCells, o.scenePath);
    if (o.time && !scene.motion.moves()) throw UsageError("--time: only a moving scene has a time; add --motion A");
    AccelerationOptions acceleration = parseAccelerationFlags(o.acceleration);
    if (o.relaxation) {
        if (acceleration.traversal == Traversal::Ray) {
            throw UsageError("--relaxation: over-relaxation applies to the per-step queries, not to ray culling (--bvh-traversal ray" +
                                     std::string(o.acceleration.bvhTraversal.empty() ? ", chosen by --accel " + o.acceleration.accel : "") +
                                     "); add --bvh-traversal pruned, paper or nearest, or --accel paper");
        }
        acceleration.relaxation = *o.relaxation;
    }
    const Shading shading = parseOption<Shading>(o.shading, "--shading");
    if (o.legend && shading != Shading::Steps) {
        throw UsageError("--legend: only --shading steps colours by a count (got --shading " + std::string(optionName(shading)) +
                                 "); add --shading steps or leave out --legend");
    }
    const std::uint32_t width = o.width ? o.width : scene.width;
    const std::uint32_t height = o.height ? o.height : scene.height;
    const std::vector<RenderShot> shots = planShots({.camera = o.camera, .orbit = o.orbit, .out = o.out, .scenePath = o.scenePath}, scene);
    const bool sequence = o.camera == kEveryCamera || o.orbit > 0;

    // A flag combination that cannot run is refused before the device, bounds or BVH cost anything.
    for (const RenderShot& shot : shots) checkOutputPaths(o, shot.image);
    TracePath path = resolveTracePath(o.acceleration.path, acceleration.traversal, scene.objects.size(), "--path");
    if (path == TracePath::Tiled && acceleration.traversal != Traversal::Ray) {
        throw UsageError("--path tiled: expected --bvh-traversal ray (tile lists serve ray culling only)");
    }

    GpuContext gpu({.deviceSelector = o.device, .validation = o.validation});
    if (o.acceleration.path == "auto") path = chooseTracePath(gpu.info, acceleration.traversal, scene.objects.size());
    if (const std::string warning = driverWarning(gpu.info); !warning.empty()) std::fprintf(stderr, "hart: %s\n", warning.c_str());

    // --bounds auto is calibrated for the first shot's view.
    const std::string objects = std::to_string(scene.objects.size()) + (scene.objects.size() == 1 ? " object" : " objects");
    const PreparedScene prepared = [&] {
        const SlowStepNotice notice("hart", "bounding " + objects + (acceleration.bvh != BvhKind::None ? " and building their BVH" : ""));
        return prepareScene(scene, acceleration, gpu, {.camera = &shots.front().camera, .width = width, .height = height});
    }();
    const auto uploadStart = std::chrono::steady_clock::now();
    std::optional<SlowStepNotice> uploading(std::in_place, "hart", "uploading " + objects);
    Renderer renderer(gpu, prepared.scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr, kTileListBudgetBytes, prepared.csgPruning);
    const TraceVariant timed{.shading = shading, .recordCost = false, .traversal = prepared.traversal, .path = path};
    renderer.prepareSize(width, height, !o.stats.empty()); // a size it cannot count is refused before any frame
    renderer.moveLeaves(o.time.value_or(0.0));
    uploading.reset();
    if (const std::string notice = renderer.csgGridNotice(); !notice.empty()) std::fprintf(stderr, "hart: %s\n", notice.c_str());
    const double uploadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - uploadStart).count();
    if (o.warmup > 0) {
        // The first frame compiles the pipelines: a minute on lavapipe for a cold cache, and a frame
        // of 10^6 objects takes a second.
        const SlowStepNotice notice("hart", "rendering the first frame (its pipelines compile first)");
        renderer.render(shots.front().camera, width, height, timed);
    }
    for (unsigned i = 1; i < o.warmup; ++i) renderer.render(shots.front().camera, width, height, timed);

    const bool statsToStdout = o.stats == kStdout;
    FILE* lines = statsToStdout ? stderr : stdout; // a pipe reading --stats - gets JSON alone
    const std::string choice = choiceText(o, prepared);
    const std::string how = std::string("bvh ") + bvhThatRan(acceleration, prepared) + ", traversal " + optionName(prepared.traversal) + ", path " +
                            optionName(path) + (choice.empty() ? "" : " (" + choice + ")");
    nlohmann::json sequenceStats{{"frames", nlohmann::json::array()}};
    double totalGpuMs = 0.0;
    for (std::size_t i = 0; i < shots.size(); ++i) {
        const RenderShot& shot = shots[i];
        const FrameResult frame = renderer.render(shot.camera, width, height, timed);
        totalGpuMs += frame.gpuMs;
        std::string statsText;
        if (!o.stats.empty()) {
            const FrameResult counted = renderer.render(shot.camera, width, height, {.shading = shading, .recordCost = true, .traversal = prepared.traversal, .path = path});
            nlohmann::json stats = frameStatsJson(o, scene, prepared, acceleration, path, gpu.info, shot.camera, counted, frame, width, height);
            stats["csg_pruning"] = optionName(prepared.csgPruning);
            stats["csg_grid"] = csgGridJson(renderer);
            stats["load_ms"] = loadMs;     // reading and checking the scene file
            stats["upload_ms"] = uploadMs; // packing the objects, BVH and groups and making the device buffers
            // Bindings the scene's storage took: above 1 where it exceeds maxStorageBufferRange.
            stats["storage_chunks"] = {{"objects", renderer.objectChunks().count}, {"bvh_nodes", renderer.bvhNodeChunks().count}};
            if (scene.motion.moves()) {
                stats["motion"] = {{"amplitude", o.motion}, {"period_s", scene.motion.periodSeconds}, {"time_s", o.time.value_or(0.0)}};
            }
            if (sequence) {
                stats["image"] = shot.image.string();
                sequenceStats["frames"].push_back(std::move(stats));
                statsText = sequenceStats.dump(2) + "\n"; // every frame so far: an interrupted sequence keeps its statistics
            } else {
                statsText = stats.dump(2) + "\n";
            }
        }
        if (gpu.validationMessages() > 0) {
            throw std::runtime_error(std::to_string(gpu.validationMessages()) + " validation message(s), see above; " +
                                     (i == 0 ? std::string("nothing written") : std::to_string(i) + " of " + std::to_string(shots.size()) + " images written"));
        }
        // All or nothing: both files are written whole under temporary names before either replaces
        // what is there, so a statistics path that cannot be written leaves an earlier image in place.
        PendingFile image(shot.image, [&](const std::filesystem::path& tmp) {
            writePngFile(tmp, o.legend ? withLegendStrip(frame.image, stepsLegend()) : frame.image);
        });
        std::optional<PendingFile> statsFile;
        if (!statsText.empty() && !statsToStdout) statsFile.emplace(o.stats, statsText);
        image.commit();
        if (statsFile) statsFile->commit();
        if (sequence) {
            std::fprintf(lines, "hart render: [%zu/%zu] wrote %s; %.2f ms GPU\n", i + 1, shots.size(), shot.image.string().c_str(), frame.gpuMs);
            std::fflush(lines);
            continue;
        }
        if (statsToStdout) {
            std::fputs(statsText.c_str(), stdout);
            std::fflush(stdout);
        }
        // One line on success: what was written, how it was traced and why, and the frame's GPU time.
        const std::string statsPart = o.stats.empty() ? "" : statsToStdout ? " and statistics to stdout" : " and " + o.stats;
        std::fprintf(lines, "hart render: wrote %s%s: %s; %.2f ms GPU\n", shot.image.string().c_str(), statsPart.c_str(), how.c_str(), frame.gpuMs);
    }
    if (sequence) {
        if (statsToStdout) std::fputs(sequenceStats.dump(2).append("\n").c_str(), stdout);
        const std::string statsPart = o.stats.empty() ? "" : statsToStdout ? " and statistics to stdout" : " and " + o.stats;
        std::fprintf(lines, "hart render: wrote %zu images, %s ... %s%s: %s; %.2f ms GPU per image (mean)\n", shots.size(),
                     shots.front().image.string().c_str(), shots.back().image.string().c_str(), statsPart.c_str(), how.c_str(),
                     totalGpuMs / static_cast<double>(shots.size()));
    }
    return 0;
}

} // namespace hart
