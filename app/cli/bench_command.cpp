#include "cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>
#include <set>
#include <ctime>
#include <thread>

#include <CLI/CLI.hpp>

#include "cli/bench_compare.h"
#include "cli/bench_plan.h"
#include "cli/csg_pruning_json.h"
#include "cli/bench_plots.h"
#include "cli/bench_progress.h"
#include "cli/bench_resume.h"
#include "measure/bench_report.h"
#include "measure/bench_results.h"
#include "util/atomic_file.h"
#include "util/build_info.h"
#include "measure/cost_heatmap.h"
#include "util/flag_checks.h"
#include "options/shared_flags.h"
#include "gpu/gpu_context.h"
#include "util/image_io.h"
#include "accel/object_bounds.h"
#include "render/scene_setup.h"
#include "render/renderer.h"

namespace hart {
namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGINT and SIGTERM: the run stops after the frame in progress, keeping finished cases.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

struct Interrupted {};

void stopIfInterrupted() {
    if (g_interrupted) throw Interrupted{};
}

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return buffer;
}

// A moving scene's clock and what moving its leaves took on the host, frame by frame (warm-up
// frames included in the clock, not in the times).
struct FrameMotion {
    std::size_t frame = 0;
    bool timing = false;
    std::vector<double> moveMs;

    void next(Renderer& renderer) {
        if (!renderer.moves()) return;
        const Clock::time_point start = Clock::now();
        renderer.moveLeaves(static_cast<double>(frame++) * kBenchMotionFrameSeconds);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        if (timing) moveMs.push_back(ms);
    }
};

// Frames timed as every case is: exactly o.frames, or o.seconds and at least o.minFrames; a
// moving scene's leaves moved before each (motion, when given).
template <class OnFrame>
void timeFrames(Renderer& renderer, const Camera& camera, std::uint32_t width, std::uint32_t height, const TraceVariant& variant,
                const BenchCommandOptions& o, std::vector<double>& gpuMs, std::vector<double>& wallMs, OnFrame onFrame,
                FrameMotion* motion = nullptr) {
    const Clock::time_point start = Clock::now();
    while (o.frames ? gpuMs.size() < o.frames : (gpuMs.size() < o.minFrames || secondsSince(start) < o.seconds)) {
        stopIfInterrupted();
        if (motion) motion->next(renderer);
        const FrameResult f = renderer.render(camera, width, height, variant, false);
        gpuMs.push_back(f.gpuMs);
        wallMs.push_back(f.wallMs);
        onFrame(gpuMs.size());
    }
}

BenchRecord runCase(const GpuContext& gpu, const BenchPlan& plan, const BenchCase& c, const BenchCommandOptions& o,
                    const std::filesystem::path& outDir, BenchProgress& progress) {
    AccelerationOptions acceleration;
    if (c.bounds == "auto") acceleration.autoBounds = true;
    else if (c.bounds != "scene") acceleration.bounds = parseOption<BoundKind>(c.bounds, "--configs bounds");
    acceleration.bvh = parseOption<BvhKind>(c.bvh, "--configs bvh");
    if (acceleration.bvh != BvhKind::None || c.traversal == "ray") {
        acceleration.traversal = parseOption<Traversal>(c.traversal, "--configs traversal");
        // The paper's variant is its builder with its query; hart's are binned SAH with pruning.
        acceleration.bvhBuild = acceleration.traversal == Traversal::Paper ? BvhBuildMethod::Paper : BvhBuildMethod::BinnedSah;
    }
    acceleration.relaxation = c.relaxation;
    acceleration.csgPruning = parseOption<CsgPruning>(c.csgPruning, "--configs csg_pruning");
    if (o.csgCells) acceleration.csgGridCells = o.csgCells;
    const Camera* planCamera = plan.scenes[c.scene].findCamera(c.camera);
    if (!planCamera) throw std::runtime_error(plan.scenes[c.scene].name + ": no camera named " + c.camera);
    const PreparedScene prepared = prepareScene(plan.scenes[c.scene], acceleration, gpu, {.camera = planCamera, .width = c.width, .height = c.height});
    const Scene& scene = prepared.scene;
    const Camera* camera = scene.findCamera(c.camera);

    BenchRecord r;
    r.id = c.id(plan.scenes);
    r.scene = scene.name;
    r.camera = c.camera;
    r.bounds = c.bounds;
    r.bvh = c.bvh;
    r.traversal = c.traversal;
    r.path = c.path;
    r.relaxation = c.relaxation;
    r.csgPruning = c.csgPruning;
    if (prepared.bvh) {
        r.bvhNodes = static_cast<std::uint32_t>(prepared.bvh->nodes.size());
        r.bvhBuildMs = prepared.bvh->buildMs;
    }
    r.width = c.width;
    r.height = c.height;
    r.objects = scene.objects.size();
    r.warmupFrames = o.warmup;

    r.boundsMs = prepared.boundsMs;
    if (prepared.autoBounds) {
        r.autoBounds = toJson(*prepared.autoBounds);
        r.autoBoundsMs = prepared.autoBoundsMs;
    }
    Renderer renderer(gpu, scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr, kTileListBudgetBytes, prepared.csgPruning);
    r.csgGrid = csgGridJson(renderer);

    const TracePath path = parseOption<TracePath>(c.path, "--configs path");
    const TraceVariant timed{.shading = Shading::Paper, .recordCost = false, .traversal = prepared.traversal, .path = path};
    renderer.prepareSize(c.width, c.height, true); // a size it cannot count is refused before timing
    progress.phase("warming up");
    FrameMotion motion;
    for (unsigned i = 0; i < o.warmup; ++i) {
        motion.next(renderer);
        renderer.render(*camera, c.width, c.height, timed, false);
    }
    progress.phase("timing");
    motion.timing = true;
    timeFrames(renderer, *camera, c.width, c.height, timed, o, r.gpuMs, r.wallMs, [&](std::size_t frames) { progress.timedFrame(frames); }, &motion);
    r.gpu = frameStatistics(r.gpuMs);
    r.wall = frameStatistics(r.wallMs);
    if (renderer.moves()) {
        // What a frame of a scene that changes every frame adds on the host: its leaves' records
        // rewritten (nothing is pruned or bounded again: both were built for the motion's reach).
        r.motion = {{"amplitude", o.motion}, {"period_s", scene.motion.periodSeconds},
                    {"frame_step_s", kBenchMotionFrameSeconds}, {"moving_leaves", renderer.movingLeafCount()},
                    {"move", toJson(frameStatistics(motion.moveMs))}, {"move_frame_ms", motion.moveMs}};
    }

    // The counting pass: never timed, so counters cannot perturb the frames above. A moving scene
    // is counted with its leaves where they are at the motion's start, not after the last timed
    // frame, whose number depends on the machine's speed under --seconds.
    progress.phase("counting");
    renderer.moveLeaves(0.0);
    const FrameResult counted = renderer.render(*camera, c.width, c.height, {.shading = Shading::Paper, .recordCost = true, .traversal = prepared.traversal, .path = path});
    r.cost = summarizeCosts(counted.costs, c.width);
    r.image = "images/" + r.id + ".png";
    r.heatmap = "heatmaps/" + r.id + ".png";
    writePng(outDir / r.image, counted.image);
    writePng(outDir / r.heatmap, evaluationHeatmapWithLegend(counted.costs, c.width, c.height));
    return r;
}

// The plan's trivial passes (benchFloorCases), each timed as a case is, as run.floors. The pass
// reads no object, so it runs over the scene's first object alone, without bounds or pruning.
nlohmann::json measureFloors(const GpuContext& gpu, const BenchPlan& plan, const BenchCommandOptions& o) {
    nlohmann::json floors = nlohmann::json::array();
    // One renderer per scene the floors come from (usually one), kept across its floors.
    std::optional<std::size_t> sceneIndex;
    std::optional<PreparedScene> prepared;
    std::optional<Renderer> renderer;
    for (const BenchFloorCase& f : benchFloorCases(plan)) {
        stopIfInterrupted();
        if (sceneIndex != f.scene) {
            renderer.reset();
            Scene one = plan.scenes[f.scene];
            if (one.objects.size() > 1) one.objects.resize(1);
            AccelerationOptions acceleration;
            acceleration.bounds = BoundKind::None;
            acceleration.csgPruning = CsgPruning::None;
            prepared = prepareScene(one, acceleration, gpu);
            renderer.emplace(gpu, prepared->scene, prepared->bounds, nullptr, kTileListBudgetBytes, CsgPruning::None);
            sceneIndex = f.scene;
        }
        const Camera* camera = prepared->scene.findCamera(f.camera);
        if (!camera) throw std::runtime_error(prepared->scene.name + ": no camera named " + f.camera);
        const TraceVariant variant{.shading = Shading::Paper, .recordCost = false, .traversal = Traversal::Linear,
                                   .path = parseOption<TracePath>(f.path, "floor path"),
                                   .trivial = f.pass == "constant" ? TrivialPass::Constant : TrivialPass::Rays};
        for (unsigned i = 0; i < o.warmup; ++i) renderer->render(*camera, f.width, f.height, variant, false);
        std::vector<double> gpuMs, wallMs;
        timeFrames(*renderer, *camera, f.width, f.height, variant, o, gpuMs, wallMs, [](std::size_t) {});
        const FrameStatistics statistics = frameStatistics(gpuMs);
        std::fprintf(stderr, "hart bench: floor %ux%u %s %s: %s\n", f.width, f.height, f.path.c_str(), f.pass.c_str(),
                     formatFrameSummary(statistics).c_str());
        floors.push_back({{"width", f.width}, {"height", f.height}, {"path", f.path}, {"pass", f.pass}, {"scene", prepared->scene.name},
                          {"camera", f.camera}, {"warmup_frames", o.warmup}, {"gpu", toJson(statistics)},
                          {"wall", toJson(frameStatistics(wallMs))}, {"gpu_frame_ms", gpuMs}});
    }
    return floors;
}

} // namespace

void addBenchCommand(CLI::App& app, BenchCommandOptions& o) {
    CLI::App* bench = app.add_subcommand("bench", "Time a matrix of scenes and configurations with GPU timestamps");
    bench->add_option("--suite", o.suite, "paper (default), quick, scaling or csg (LipschitzPruning's trees and molecule)")
        ->check(oneOfFlag({"paper", "quick", "scaling", "csg"}));
    bench->add_option("--scenes", o.scenes, "Scene files instead of a suite (every camera of each)");
    bench->add_option("--configs", o.configs,
                      "The matrix's axes, words key=value,value: bounds (" + offeredList<BoundKind>({"auto", "scene"}) + "), bvh (" +
                          offeredList<BvhKind>() + "), traversal (" + offeredList<Traversal>() +
                          "), relaxation (numbers in [0, 1)) and path (" + offeredList<TracePath>({"auto"}) +
                          "); e.g. \"bvh=none,box traversal=pruned,ray\" (default: the suite's; each axis left out too)");
    CLI::Option* seconds = bench->add_option("--seconds", o.seconds, "Timed seconds per case")
                               ->check(floatFlag(kBenchMinSeconds, kBenchMaxSeconds, false, false, "a number of seconds in [0.01, 3600]"))
                               ->capture_default_str();
    CLI::Option* frames = bench->add_option("--frames", o.frames, "Exactly this many timed frames per case (instead of --seconds)")
                              ->check(CLI::Range(1u, kBenchMaxFrames))->excludes(seconds);
    bench->add_option("--min-frames", o.minFrames, "With --seconds: time at least this many frames per case")
        ->check(CLI::Range(1u, kBenchMaxFrames))->excludes(frames)->capture_default_str();
    bench->add_option("--warmup", o.warmup, "Untimed frames before timing each case")->check(CLI::Range(0u, kBenchMaxWarmup))->capture_default_str();
    bench->add_option("--max-objects", o.maxObjects, "Only the scenes of at most this many objects (e.g. the scaling suite up to 100000)")
        ->check(CLI::Range(1u, static_cast<unsigned>(kMaxSceneObjects)));
    bench->add_option("--width", o.width, "Image width for every case (default: the suite's or scene's)")->check(CLI::Range(1u, unsigned{kMaxImageSide}));
    bench->add_option("--height", o.height, "Image height for every case (default: the suite's or scene's)")->check(CLI::Range(1u, unsigned{kMaxImageSide}));
    addMotionFlag(*bench, o.motion);
    addCsgCellsFlag(*bench, o.csgCells);
    bench->add_option("--out", o.out, "Output folder (results.json, results.csv, report.md, images/, heatmaps/, plots/); "
                                      "one with files in it only with --force")
        ->check(nonEmptyFlag("a folder name"))->capture_default_str();
    bench->add_flag("--force", o.force, "Replace what an earlier run left in --out (its results, report, images, heatmaps and plots)");
    bench->add_option("--device", o.device, "Vulkan device: index or part of its name")->check(nonEmptyFlag("a device index or name"));
    bench->add_flag("--validation", o.validation, "Enable the Khronos validation layer; any message fails the run");
    // Every option above is about running; --against runs nothing, so it refuses them.
    const std::vector<CLI::Option*> runOptions = bench->get_options([&](CLI::Option* option) { return option != bench->get_help_ptr(); });
    CLI::Option* compare = bench->add_option("--compare", o.compare,
        "An earlier results.json: after the run, report time ratios and counter changes per case; exit 3 when a counter "
        "changed beyond tolerance");
    CLI::Option* against = bench->add_option("--against", o.against, "With --compare: a results.json to compare, running nothing")
                               ->needs(compare);
    for (CLI::Option* option : runOptions) against->excludes(option);
    CLI::Option* resume = bench->add_option("--resume", o.resume,
        "An interrupted run's --out folder: run the cases it has not finished, with its settings, into it");
    for (CLI::Option* option : runOptions) {
        if (option->get_name() != "--validation") resume->excludes(option);
    }
    resume->excludes(against);
    bench->add_flag("--no-plots", o.noPlots, "Do not run tools/bench_report.py for plots/ (report.md is written all the same)")
        ->excludes(against);
    bench->add_option("--counter-tolerance", o.counterTolerance, "Percent a per-pixel counter may change")
        ->check(floatFlag(0.0, 100.0, false, false, "a percentage in [0, 100]"))->needs(compare)->capture_default_str();
    bench->add_option("--hit-tolerance", o.hitTolerance, "Pixels hit_pixels and other pixel counts may change")
        ->check(CLI::Range(0u, unsigned{kMaxImageSide} * unsigned{kMaxImageSide}))->needs(compare)->capture_default_str();
    bench->add_flag("--verbose", o.verbose, "With --compare: every counter of every case, not only those that moved")->needs(compare);
}

namespace {

// The plan of a fresh run or of a resumed one. A bad request typed on the command line throws
// UsageError, the user's mistake (exit 2, hart_main.cpp); a resumed run's settings come from
// its results.json, so their errors name that file instead.
BenchPlan makePlan(const BenchCommandOptions& settings, const std::string& resume) {
    const auto make = [&] {
        BenchPlan plan = makeBenchPlan({.suite = settings.suite, .sceneFiles = settings.scenes, .axes = parseConfigAxes(settings.configs),
                                        .width = settings.width, .height = settings.height, .maxObjects = settings.maxObjects});
        for (Scene& scene : plan.scenes) {
            setSceneMotion(scene, settings.motion, "scene " + scene.name);
            checkCsgCellsFlag(scene, settings.csgCells, "scene " + scene.name);
        }
        return plan;
    };
    if (resume.empty()) return make();
    try {
        return make();
    } catch (const std::runtime_error& e) {
        badResume(std::filesystem::path(resume) / "results.json", std::string("run.settings: ") + e.what());
    }
}

// The end of a run that finished its cases: the fastest configuration per view on stdout, then
// the plots (seconds of matplotlib, so after the table), report.md, and the files written.
void reportRun(const BenchCommandOptions& o, const std::filesystem::path& outDir, const nlohmann::json& run, const FinishedCases& finished,
               const std::vector<BenchRecord>& records) {
    std::vector<BenchReportCase> cases;
    for (const nlohmann::json& c : finished.cases) cases.push_back(benchReportCase(c));
    for (const BenchRecord& r : records) cases.push_back(benchReportCase(toJson(r)));
    std::printf("\n%s\n", formatBenchSummary(cases).c_str());
    if (const std::string floors = formatBenchFloors(benchFloors(run)); !floors.empty()) std::printf("%s\n", floors.c_str());
    std::fflush(stdout);

    BenchPlots plots;
    if (!o.noPlots) plots = makeBenchPlots(outDir);
    if (g_interrupted) plots = {.files = {}, .skipped = "interrupted", .failed = ""}; // Ctrl-C reached the script too
    if (!plots.skipped.empty()) std::printf("plots skipped: %s\n", plots.skipped.c_str());
    std::fflush(stdout);
    if (!plots.failed.empty()) std::fprintf(stderr, "hart: warning: plots failed: %s\n", plots.failed.c_str());
    writeFileAtomically(outDir / "report.md", benchReportMarkdown(run, cases, plots.files));

    std::string wrote = "wrote " + (outDir / "results.json").string() + ", " + (outDir / "results.csv").string() + ", " +
                        (outDir / "report.md").string();
    if (!plots.files.empty()) wrote += ", " + (outDir / "plots").string() + "/ (" + std::to_string(plots.files.size()) + " plots)";
    std::printf("%s\n", wrote.c_str());
    std::fflush(stdout);
}

// What hart bench writes into --out; --force removes these and nothing else.
const std::vector<std::string> kRunOutputs{"results.json", "results.csv", "report.md", "images", "heatmaps", "plots"};

// A fresh run goes into a folder that is not there or holds nothing: a second run into an old
// folder would mix its images with the old ones, or replace a finished run the user still wants.
void prepareOutputFolder(const std::filesystem::path& outDir, bool force) {
    std::error_code error;
    if (std::filesystem::exists(outDir, error) && !std::filesystem::is_directory(outDir, error)) {
        throw UsageError("--out " + outDir.string() + ": is a file; expected a folder");
    }
    if (!std::filesystem::is_directory(outDir, error) || std::filesystem::is_empty(outDir, error)) return;
    if (!force) {
        const bool hasRun = std::filesystem::exists(outDir / "results.json", error);
        throw UsageError("--out " + outDir.string() + ": " + (hasRun ? "holds an earlier run (results.json)" : "is not empty") +
                         "; add --force to replace it, choose another folder" +
                         (hasRun ? ", or continue an interrupted run with --resume " + outDir.string() : ""));
    }
    for (const std::string& name : kRunOutputs) {
        std::filesystem::remove_all(outDir / name, error);
        if (error) throw std::runtime_error("--force: cannot remove " + (outDir / name).string() + ": " + error.message());
    }
}

// The combinations of --configs' axes that run no case of their own, one line per reason, so a
// matrix never shrinks silently.
void announceSkipped(const BenchPlan& plan) {
    for (const auto& [reason, count] : plan.skipped) {
        std::fprintf(stderr, "hart bench: --configs: %zu combination(s) run no case of their own: %s\n", count, reason.c_str());
    }
}

// --compare after a run: every case of the folder, the finished ones first.
int compareWithOld(const std::optional<BenchResultsFile>& oldRun, const FinishedCases& finished, const std::vector<BenchRecord>& records,
                   const std::filesystem::path& outDir, const BenchCompareTolerance& tolerance, bool verbose) {
    if (!oldRun) return 0;
    nlohmann::json cases = nlohmann::json::array();
    for (const nlohmann::json& c : finished.cases) cases.push_back(c);
    for (const BenchRecord& r : records) cases.push_back(toJson(r));
    return reportComparison(*oldRun, parseBenchResults(nlohmann::json{{"cases", cases}}, (outDir / "results.json").string()), tolerance,
                            verbose);
}

} // namespace

int runBenchCommand(const BenchCommandOptions& o, const std::string& commandLine) {
    // Read the old file first: a typo in its name should not cost a whole run.
    const std::optional<BenchResultsFile> oldRun = o.compare.empty() ? std::nullopt : std::optional(loadBenchResults(o.compare));
    const BenchCompareTolerance tolerance{.relative = o.counterTolerance / 100.0, .pixels = o.hitTolerance};
    if (!o.against.empty()) return reportComparison(*oldRun, loadBenchResults(o.against), tolerance, o.verbose);

    // A resumed run takes every setting from the interrupted run's results.json.
    BenchCommandOptions settings = o;
    FinishedCases finished;
    nlohmann::json resumedRun;
    if (!o.resume.empty()) resumedRun = readInterruptedRun(o, settings, finished);

    const BenchPlan plan = makePlan(settings, o.resume);
    if (!o.resume.empty()) checkFinishedCases(o.resume, finished);
    const std::filesystem::path outDir = settings.out;
    if (o.resume.empty()) prepareOutputFolder(outDir, o.force);
    if (o.resume.empty() && !settings.configs.empty()) announceSkipped(plan);
    std::set<std::string> done;
    for (const nlohmann::json& c : finished.cases) done.insert(c.at("id").get<std::string>());
    const std::size_t remaining = static_cast<std::size_t>(
        std::count_if(plan.cases.begin(), plan.cases.end(), [&](const BenchCase& c) { return !done.count(c.id(plan.scenes)); }));
    if (!o.resume.empty() && remaining == 0) {
        std::fprintf(stderr, "hart bench: all %zu case(s) in %s were already done; nothing to run\n", plan.cases.size(), outDir.string().c_str());
        return compareWithOld(oldRun, finished, {}, outDir, tolerance, o.verbose);
    }

    GpuContext gpu({.deviceSelector = settings.device, .validation = settings.validation});
    if (const std::string warning = driverWarning(gpu.info); !warning.empty()) std::fprintf(stderr, "hart: %s\n", warning.c_str());

    nlohmann::json run{{"suite", plan.suite},
                             {"command", commandLine},
                             {"device", gpu.info.name},
                             {"driver", gpu.info.driver},
                             {"vulkan_api", gpu.info.apiVersion},
                             {"cpu_count", std::thread::hardware_concurrency()},
                             {"hart_version", HART_VERSION},
                             {"hart_commit", gitCommit()},
                             {"date", utcNow()},
                             {"seconds_per_case", settings.frames ? 0.0 : settings.seconds},
                             {"min_frames_per_case", settings.frames ? 0u : settings.minFrames},
                             {"frames_per_case", settings.frames},
                             {"warmup_frames", settings.warmup},
                             {"motion", settings.motion},
                             {"settings", benchSettingsJson(settings)}};
    if (!resumedRun.is_null()) {
        run = resumedRun; // the first run's record stands; each resumption is added to it
        run["resumed"].push_back({{"date", utcNow()}, {"command", commandLine}, {"hart_commit", gitCommit()}});
    }
    std::vector<BenchRecord> records;
    std::size_t onDisk = finished.cases.size(); // cases results.json holds: what a resume keeps
    BenchProgress progress(plan.cases.size(), finished.cases.size(),
                           {.seconds = settings.seconds, .minFrames = settings.minFrames, .frames = settings.frames});
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    try {
        // The device's floor first, beside which every case is reported; a resumed run keeps the
        // floors its first session measured with its first cases.
        if (!run.contains("floors")) run["floors"] = measureFloors(gpu, plan, settings);
        for (const BenchCase& c : plan.cases) {
            if (done.count(c.id(plan.scenes))) continue;
            stopIfInterrupted();
            progress.startCase(c.id(plan.scenes));
            records.push_back(runCase(gpu, plan, c, settings, outDir, progress));
            if (gpu.validationMessages() > 0) {
                throw std::runtime_error(std::to_string(gpu.validationMessages()) + " validation message(s), see above");
            }
            writeBenchResults(outDir, run, finished, records);
            onDisk = finished.cases.size() + records.size();
            progress.finishCase(records.back());
        }
    } catch (const Interrupted&) {
        progress.clear();
        // Before the first case of a fresh run there is no results.json, so nothing to resume.
        if (onDisk == 0 && o.resume.empty()) {
            std::fprintf(stderr, "hart: interrupted before the first of %zu cases finished; nothing was written to %s\n", plan.cases.size(),
                         outDir.string().c_str());
            return kBenchInterruptedStatus;
        }
        std::fprintf(stderr, "hart: interrupted: %zu of %zu cases are in %s; continue with: hart bench --resume %s\n", onDisk,
                     plan.cases.size(), outDir.string().c_str(), outDir.string().c_str());
        return kBenchInterruptedStatus;
    } catch (const std::exception& e) {
        // A case failed (a lost device, a validation message, ...): the finished ones are on disk.
        progress.clear();
        if (onDisk == 0 && o.resume.empty()) throw; // nothing to resume: the plain error
        std::fprintf(stderr, "hart: %s; %zu of %zu cases are in %s; continue with: hart bench --resume %s\n", e.what(), onDisk,
                     plan.cases.size(), outDir.string().c_str(), outDir.string().c_str());
        return 1;
    }
    reportRun(o, outDir, run, finished, records);
    return compareWithOld(oldRun, finished, records, outDir, tolerance, o.verbose);
}

} // namespace hart
