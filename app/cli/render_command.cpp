#include "cli/render_command.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "util/atomic_file.h"
#include "util/build_info.h"
#include "measure/cost_summary.h"
#include "util/flag_checks.h"
#include "gpu/gpu_context.h"
#include "util/image_io.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "render/scene_setup.h"

namespace hart {
namespace {

Shading parseShading(const std::string& name) {
    if (name == "paper") return Shading::Paper;
    if (name == "lit") return Shading::Lit;
    if (name == "steps") return Shading::Steps;
    throw std::runtime_error("--shading " + name + ": expected paper, lit or steps");
}

// A scene or camera name as a file-name part: anything but [A-Za-z0-9._-] becomes '_', so a name
// can never point the default output elsewhere.
std::string fileNamePart(const std::string& name) {
    std::string out = name;
    for (char& c : out) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
        if (!safe) c = '_';
    }
    if (out.find_first_not_of('.') == std::string::npos) out = "_" + out;
    return out;
}

// The image must be a PNG, and neither output may be the scene or the other output: each would be
// replaced by what is written last.
void checkOutputPaths(const RenderCommandOptions& o, const std::filesystem::path& out) {
    checkPngOutputName("--out", out);
    if (sameFile(out, o.scenePath)) throw std::runtime_error("--out " + out.string() + ": is the scene file; expected another file name");
    if (o.stats.empty()) return;
    if (sameFile(o.stats, o.scenePath)) throw std::runtime_error("--stats " + o.stats + ": is the scene file; expected another file name");
    if (sameFile(o.stats, out)) throw std::runtime_error("--stats " + o.stats + ": is also the image (--out); expected another file name");
}

nlohmann::json deviceJson(const DeviceInfo& info) {
    return {{"device", info.name}, {"driver", info.driver}, {"vulkan_api", info.apiVersion}};
}

} // namespace

void addRenderCommand(CLI::App& app, RenderCommandOptions& o) {
    CLI::App* render = app.add_subcommand("render", "Render one scene from one camera to a PNG");
    render->add_option("scene", o.scenePath, "Scene file (JSON, see docs/scene-format.md)")->required();
    render->add_option("--camera", o.camera, "Named camera (default: the scene's first)")->check(nonEmptyFlag("a camera name"));
    render->add_option("--width", o.width, "Image width (default: the scene's)")->check(CLI::Range(1u, unsigned{kMaxImageSide}));
    render->add_option("--height", o.height, "Image height (default: the scene's)")->check(CLI::Range(1u, unsigned{kMaxImageSide}));
    render->add_option("--shading", o.shading, "paper, lit or steps")->check(CLI::IsMember({"paper", "lit", "steps"}));
    render->add_option("--out", o.out, "Output PNG (default: <scene>_<camera>.png)")->check(nonEmptyFlag("a file name"));
    render->add_option("--stats", o.stats, "Write per-frame statistics (JSON), counted on the device")->check(nonEmptyFlag("a file name"));
    render->add_option("--bounds", o.acceleration.bounds,
                       "Early-out bound for every object: none, sphere, box, or auto (per primitive type, by a cost model on small counting "
                       "renders of this view) (default: each object's)")
        ->check(CLI::IsMember({"none", "sphere", "box", "auto"}));
    render->add_option("--bound-estimator", o.acceleration.boundEstimator,
                       "auto (analytic where known, else numerical), analytic or numerical (the paper's sampling, made conservative)")
        ->check(CLI::IsMember({"auto", "analytic", "numerical"}));
    render->add_option("--bound-threshold", o.acceleration.boundThreshold, "Early-out threshold (default: the scene's, 0.001)")
        ->check(floatFlag(0.0, kMaxFlagFloat, true, false, "a number > 0"));
    render->add_option("--bvh", o.acceleration.bvh, "Scene BVH node bounds: none (brute force), sphere or box")->check(CLI::IsMember({"none", "sphere", "box"}));
    render->add_option("--bvh-traversal", o.acceleration.bvhTraversal,
                       "pruned (the paper's query, nearest first, branch and bound), paper, nearest (down to the leaves' bounds), "
                       "or ray (ray-versus-bound culling: each ray marches only through the bounds it crosses; also without --bvh)")
        ->check(CLI::IsMember({"paper", "pruned", "nearest", "ray"}));
    render->add_option("--bvh-build", o.acceleration.bvhBuild, "binned (binned SAH) or paper (the paper's builder)")->check(CLI::IsMember({"paper", "binned"}));
    render->add_option("--bvh-leaf-size", o.acceleration.bvhLeafSize, "Most objects per BVH leaf (default: binned 4, paper 1)")->check(CLI::Range(1u, 64u));
    render->add_option("--relaxation", o.relaxation,
                       "Over-relaxed sphere tracing: steps of (1 + W) d, in [0, 1) (default: the scene's, 0); not with --bvh-traversal ray")
        ->check(floatFlag(0.0, 1.0, false, true, "a number in [0, 1)"));
    render->add_option("--path", o.path, "Trace pipeline: auto (default: tiled for --bvh-traversal ray with 4 or more objects; else fragment), "
                       "fragment (a full-screen triangle), compute (8x8 tiles into a storage image) or tiled "
                       "(compute after a pass listing the objects each 4x4 patch's frustum touches; needs --bvh-traversal ray)")
        ->check(CLI::IsMember({"auto", "fragment", "compute", "tiled"}));
    render->add_option("--device", o.device, "Vulkan device: index or part of its name")->check(nonEmptyFlag("a device index or name"));
    render->add_option("--warmup", o.warmup, "Untimed frames before the timed one")->check(CLI::Range(0u, 1000u));
    render->add_flag("--validation", o.validation, "Enable the Khronos validation layer; any message fails the run");
}

int runRenderCommand(const RenderCommandOptions& o) {
    const Scene scene = loadScene(o.scenePath);
    AccelerationOptions acceleration = parseAccelerationFlags(o.acceleration);
    if (o.relaxation) acceleration.relaxation = *o.relaxation;
    const Camera* camera = o.camera.empty() ? &scene.cameras.front() : scene.findCamera(o.camera);
    if (!camera) {
        std::string names;
        for (const Camera& c : scene.cameras) names += (names.empty() ? "" : ", ") + c.name;
        throw std::runtime_error("--camera " + o.camera + ": " + o.scenePath + " has no such camera (it has: " + names + ")");
    }
    const Shading shading = parseShading(o.shading);
    const std::uint32_t width = o.width ? o.width : scene.width;
    const std::uint32_t height = o.height ? o.height : scene.height;
    const std::filesystem::path out = o.out.empty() ? std::filesystem::path(fileNamePart(scene.name) + "_" + fileNamePart(camera->name) + ".png") : std::filesystem::path(o.out);

    // A flag combination that cannot run is refused before the device, bounds or BVH cost anything.
    checkOutputPaths(o, out);
    TracePath path = resolveTracePath(o.path, acceleration.traversal, scene.objects.size(), "--path");
    if (path == TracePath::Tiled && acceleration.traversal != Traversal::Ray) {
        throw std::runtime_error("--path tiled: expected --bvh-traversal ray (tile lists serve ray culling only)");
    }

    GpuContext gpu({.deviceSelector = o.device, .validation = o.validation});
    if (o.path == "auto") path = chooseTracePath(gpu.info, acceleration.traversal, scene.objects.size());
    if (const std::string warning = driverWarning(gpu.info); !warning.empty()) std::fprintf(stderr, "hart: %s\n", warning.c_str());

    const PreparedScene prepared = prepareScene(scene, acceleration, gpu, {.camera = camera, .width = width, .height = height});
    Renderer renderer(gpu, prepared.scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr);
    const TraceVariant timed{.shading = shading, .recordCost = false, .traversal = prepared.traversal, .path = path};
    renderer.prepareSize(width, height, !o.stats.empty()); // a size it cannot count is refused before any frame
    for (unsigned i = 0; i < o.warmup; ++i) renderer.render(*camera, width, height, timed);
    const FrameResult frame = renderer.render(*camera, width, height, timed);

    std::string statsText;
    if (!o.stats.empty()) {
        const FrameResult counted = renderer.render(*camera, width, height, {.shading = shading, .recordCost = true, .traversal = prepared.traversal, .path = path});
        nlohmann::json stats = toJson(summarizeCosts(counted.costs, width));
        stats.update(deviceJson(gpu.info));
        stats["scene"] = scene.name;
        stats["camera"] = camera->name;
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
        stats["bvh"] = o.acceleration.bvh;
        stats["bvh_traversal"] = traversalName(prepared.traversal);
        stats["path"] = tracePathName(path); // what ran; path_requested says whether auto chose it
        stats["path_requested"] = o.path;
        if (prepared.bvh) {
            stats["bvh_build"] = o.acceleration.bvhBuild;
            stats["bvh_build_ms"] = prepared.bvh->buildMs;
            stats["bvh_nodes"] = prepared.bvh->nodes.size();
            stats["bvh_leaves"] = prepared.bvh->leafCount;
            stats["bvh_depth"] = prepared.bvh->depth;
        }
        stats["gpu_ms"] = frame.gpuMs;
        stats["wall_ms"] = frame.wallMs;
        stats["hart_version"] = HART_VERSION;
        stats["hart_commit"] = gitCommit();
        statsText = stats.dump(2) + "\n";
    }
    if (gpu.validationMessages() > 0) {
        throw std::runtime_error(std::to_string(gpu.validationMessages()) + " validation message(s), see above; nothing written");
    }

    // All or nothing: both files are written whole under temporary names before either replaces
    // what is there, so a statistics path that cannot be written leaves an earlier image in place.
    PendingFile image(out, [&](const std::filesystem::path& tmp) { writePngFile(tmp, frame.image); });
    std::optional<PendingFile> statsFile;
    if (!statsText.empty()) statsFile.emplace(o.stats, statsText);
    image.commit();
    if (statsFile) statsFile->commit();
    return 0;
}

} // namespace hart
