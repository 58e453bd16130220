#include "cli/bench_plan.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "measure/bench_report.h"
#include "scenegen/lp_import.h"
#include "scenegen/paper_scenes.h"
#include "scenegen/random_scene.h"
#include "scene/scene_json.h"
#include "render/trace_pipeline.h"
#include "util/suggest.h"

namespace hart {
namespace {

std::vector<std::string> splitList(const std::string& text, char separator) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, separator);) {
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

// Splits a word's values at every comma, keeping empty ones ("none,,box", ",none", "none,") so
// that they are refused rather than read as a shorter list.
std::vector<std::string> splitValues(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1) {
        out.push_back(text.substr(start, comma - start));
    }
    out.push_back(text.substr(start));
    return out;
}

const std::vector<std::string> kConfigKeys{"bounds", "bvh", "traversal", "relaxation", "path", "csg_pruning"};

[[noreturn]] void badRequest(const std::string& message) { throw UsageError(message); }

// The part of a case id a relaxation gives; two values with the same part would share ids.
std::string relaxationIdPart(float relaxation) {
    if (!(relaxation > 0.0f)) return "";
    char text[32];
    std::snprintf(text, sizeof text, "-relax%g", static_cast<double>(relaxation));
    return text;
}

// Every camera x bounds x BVH configuration. The distance queries (paper, pruned, nearest) need a
// BVH, so "none" BVH runs them once as brute force (also for traversal=ray alone: the baseline
// every speedup is over); ray culling runs with or without one, and
// once per BVH whatever the bounds (it uses both of every object's bounds, not the early out).
// What a combination of the axes does not run is counted in plan.skipped, by reason.
void addCases(BenchPlan& plan, std::size_t scene, const std::vector<std::string>& cameras, const std::vector<std::string>& bounds,
              const std::vector<std::string>& bvhs, const std::vector<std::string>& traversals, std::uint32_t width,
              std::uint32_t height) {
    const bool withRay = std::find(traversals.begin(), traversals.end(), "ray") != traversals.end();
    const std::size_t queryCount = traversals.size() - (withRay ? 1 : 0);
    for (const std::string& camera : cameras) {
        for (const std::string& bvh : bvhs) {
            std::vector<std::string> queries{"none"};
            if (bvh != "none") {
                queries.clear();
                for (const std::string& t : traversals) {
                    if (t != "ray") queries.push_back(t);
                }
            } else if (queryCount > 1) {
                plan.skipped[kSkipBruteForceOnce] += (queryCount - 1) * bounds.size();
            }
            for (const std::string& traversal : queries) {
                for (const std::string& b : bounds) plan.cases.push_back({scene, camera, b, bvh, traversal, width, height});
            }
            if (withRay) {
                plan.cases.push_back({scene, camera, bounds.front(), bvh, "ray", width, height});
                if (bounds.size() > 1) plan.skipped[kSkipRayOncePerBvh] += bounds.size() - 1;
            }
        }
    }
}

// The paper suite's defaults: every bound and BVH kind, and the traversals it compares.
const std::vector<std::string> kNoBvh{"none"};
const std::vector<std::string> kAllBounds = offeredNames<BoundKind>();
const std::vector<std::string> kAllBvh = offeredNames<BvhKind>();
const std::vector<std::string> kAllTraversals{"paper", "pruned", "ray"};

std::vector<std::string> orDefault(const std::vector<std::string>& axis, const std::vector<std::string>& fallback) {
    return axis.empty() ? fallback : axis;
}

void checkValues(const std::string& word, const std::string& key, const std::vector<std::string>& values,
                 const std::vector<std::string>& allowed) {
    for (const std::string& v : values) {
        if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
            std::string list;
            for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
            badRequest("--configs " + word + ": " + key + " " + v + " is not one of " + list + didYouMean(v, allowed));
        }
    }
}

std::vector<std::string> cameraNames(const Scene& scene) {
    std::vector<std::string> names;
    for (const Camera& c : scene.cameras) names.push_back(c.name);
    return names;
}

} // namespace

std::string BenchCase::id(const std::vector<Scene>& scenes) const {
    const std::string bvhPart = bvh == "none" ? (traversal == "ray" ? "-ray" : "") : "-bvh" + bvh + "-" + traversal;
    const std::string pathPart = path == "fragment" ? "" : "-" + path;
    const std::string pruningPart = csgPruning == "none" ? "-unpruned" : "";
    return scenes.at(scene).name + "-" + camera + "-" + bounds + bvhPart + relaxationIdPart(relaxation) + pathPart + pruningPart + "-" +
           std::to_string(width) + "x" + std::to_string(height);
}

BenchConfigAxes parseConfigAxes(const std::string& text) {
    BenchConfigAxes axes;
    std::set<std::string> keys;
    for (const std::string& word : splitList(text, ' ')) {
        const std::size_t eq = word.find('=');
        if (eq == std::string::npos) badRequest("--configs " + word + ": expected key=value,value (e.g. bounds=none,box)");
        const std::string key = word.substr(0, eq);
        if (eq + 1 == word.size()) badRequest("--configs " + word + ": no values after '='");
        const std::vector<std::string> values = splitValues(word.substr(eq + 1));
        if (std::find(values.begin(), values.end(), "") != values.end()) {
            badRequest("--configs " + word + ": an empty value (expected values separated by single commas, e.g. " + key + "=a,b)");
        }
        // The last of two words would win silently; one word lists every value of its key.
        if (!keys.insert(key).second) badRequest("--configs " + key + ": given twice (list all its values once, e.g. " + key + "=a,b)");
        if (key == "bounds") {
            checkValues(word, key, values, offeredNames<BoundKind>({"auto", "scene"}));
            axes.bounds = values;
        } else if (key == "bvh") {
            checkValues(word, key, values, kAllBvh);
            axes.bvh = values;
        } else if (key == "traversal") {
            checkValues(word, key, values, offeredNames<Traversal>());
            axes.traversal = values;
        } else if (key == "relaxation") {
            for (std::size_t i = 0; i < values.size(); ++i) {
                const std::string& v = values[i];
                char* end = nullptr;
                const float w = std::strtof(v.c_str(), &end);
                // The negated test also refuses nan, which fails every comparison.
                if (end == v.c_str() || *end != '\0' || !(w >= 0.0f && w < 1.0f)) {
                    badRequest("--configs " + word + ": relaxation " + v + " is not a number in [0, 1)");
                }
                for (std::size_t k = 0; k < i; ++k) {
                    if (relaxationIdPart(axes.relaxation[k]) == relaxationIdPart(w)) {
                        badRequest("--configs relaxation: " + (values[k] == v ? v + " listed twice" : values[k] + " and " + v + " are the same value"));
                    }
                }
                axes.relaxation.push_back(w);
            }
        } else if (key == "path") {
            checkValues(word, key, values, offeredNames<TracePath>({"auto"}));
            axes.path = values;
        } else if (key == "csg_pruning") {
            checkValues(word, key, values, offeredNames<CsgPruning>());
            axes.csgPruning = values;
        } else {
            badRequest("--configs " + word + ": unknown key " + key + didYouMean(key, kConfigKeys) +
                       " (expected bounds, bvh, traversal, relaxation, path or csg_pruning)");
        }
        // A value twice would run its cases twice, under one id.
        for (auto v = values.begin(); v != values.end(); ++v) {
            if (std::find(values.begin(), v, *v) != v) badRequest("--configs " + key + ": " + *v + " listed twice");
        }
    }
    return axes;
}

namespace {

// Case ids start with the scene's name, so a second scene of one name (the same file twice, or
// two files naming their scenes alike) would overwrite the first one's images. Checks the last.
void refuseSameName(const std::vector<std::string>& files, const std::vector<Scene>& scenes) {
    const std::size_t last = scenes.size() - 1;
    for (std::size_t i = 0; i < last; ++i) {
        if (scenes[i].name != scenes[last].name) continue;
        std::error_code error;
        if (files[i] == files[last] || std::filesystem::equivalent(files[i], files[last], error)) {
            badRequest("--scenes: " + files[last] + " listed twice");
        }
        badRequest("--scenes: " + files[i] + " and " + files[last] + " are both named \"" + scenes[last].name + "\"");
    }
}

// Each case's images are named by its id, so two cases of one id would overwrite each other. The
// checks above refuse the ways a request can repeat itself; this catches what they cannot, such
// as scene "a-b" with camera "c" beside scene "a" with camera "b-c".
void refuseRepeatedIds(const BenchPlan& plan) {
    std::set<std::string> ids;
    for (const BenchCase& c : plan.cases) {
        if (!ids.insert(c.id(plan.scenes)).second) {
            badRequest("two cases would both be named " + c.id(plan.scenes) + " (rename a scene or a camera)");
        }
    }
}

BenchPlan makeSuitePlan(const BenchPlanRequest& request) {
    BenchPlan plan;
    const auto sized = [&](std::uint32_t w, std::uint32_t h) {
        return std::pair{request.width ? request.width : w, request.height ? request.height : h};
    };
    if (!request.sceneFiles.empty()) {
        if (!request.suite.empty()) badRequest("--suite and --scenes: give one or the other");
        plan.suite = "custom";
        for (const std::string& file : request.sceneFiles) {
            plan.scenes.push_back(loadScene(file));
            const Scene& s = plan.scenes.back();
            refuseSameName(request.sceneFiles, plan.scenes);
            const auto [w, h] = sized(s.width, s.height);
            addCases(plan, plan.scenes.size() - 1, cameraNames(s), orDefault(request.axes.bounds, {"scene"}), orDefault(request.axes.bvh, kNoBvh),
                     orDefault(request.axes.traversal, kAllTraversals), w, h);
        }
        return plan;
    }
    plan.suite = request.suite.empty() ? "paper" : request.suite;
    if (plan.suite == "paper") {
        // The paper's 18 early-out cases (six shapes) and its BVH scenes (Low, Medium, High).
        plan.scenes = paperScenes();
        const auto [w, h] = sized(600, 600);
        for (std::size_t i = 0; i < plan.scenes.size(); ++i) {
            const bool bvhScene = plan.scenes[i].name == "low" || plan.scenes[i].name == "medium" || plan.scenes[i].name == "high";
            // The early-out experiment varies bounds; the BVH experiment varies the tree (bounds none, as the paper).
            const std::vector<std::string> defaultBounds = bvhScene ? std::vector<std::string>{"none"} : kAllBounds;
            addCases(plan, i, {"close", "normal"}, orDefault(request.axes.bounds, defaultBounds),
                     orDefault(request.axes.bvh, bvhScene ? kAllBvh : kNoBvh), orDefault(request.axes.traversal, kAllTraversals), w, h);
        }
    } else if (plan.suite == "quick") {
        // Seconds in total: enough to exercise every output for tests.
        std::vector<Scene> all = paperScenes();
        plan.scenes.push_back(*findPaperScene(all, "link"));
        plan.scenes.push_back(*findPaperScene(all, "low"));
        const auto [w, h] = sized(64, 64);
        const std::vector<std::string> bounds = orDefault(request.axes.bounds, {"none", "box"});
        addCases(plan, 0, {"close"}, bounds, orDefault(request.axes.bvh, kNoBvh), orDefault(request.axes.traversal, kAllTraversals), w, h);
        addCases(plan, 1, {"normal"}, orDefault(request.axes.bounds, {"none"}), orDefault(request.axes.bvh, {"none", "box"}),
                 orDefault(request.axes.traversal, {"pruned"}), w, h);
    } else if (plan.suite == "scaling") {
        // Random walls of growing size that fill the view, so every count covers the same part of
        // the screen (about a quarter hit), so that time against count measures scaling alone; 10^5
        // for the target of 10^5 objects over a quarter of the screen within 100 ms, and on to the
        // format's 2 * 10^6 (split over several bindings where one cannot see them, as on
        // lavapipe). Brute force only while it finishes in seconds per frame; past 10^5 only ray
        // culling, the default, whose frame time the per-step queries exceed many times there.
        const auto [w, h] = sized(600, 600);
        for (std::size_t count : {16u, 64u, 256u, 1024u, 4096u, 16384u, 65536u, 100000u, 1000000u, 2000000u}) {
            if (request.maxObjects > 0 && count > request.maxObjects) continue;
            plan.scenes.push_back(randomScene({.count = count, .seed = 1, .layout = RandomSceneOptions::Layout::Wall}));
            const std::vector<std::string> bvhs = count <= 256 ? std::vector<std::string>{"none", "box"} : std::vector<std::string>{"box"};
            const std::vector<std::string> traversals = count <= 100000 ? std::vector<std::string>{"pruned", "nearest", "ray"}
                                                                         : std::vector<std::string>{"ray"};
            addCases(plan, plan.scenes.size() - 1, {"main"}, orDefault(request.axes.bounds, {"none"}), orDefault(request.axes.bvh, bvhs),
                     orDefault(request.axes.traversal, traversals), w, h);
        }
    } else if (plan.suite == "csg") {
        // LipschitzPruning's scenes as import-lp converts them, from its default view at the size
        // its frame times were measured at (docs/results.md, CSG trees). Files of the checkout
        // hart is built from. The whole tree at every step only where it takes seconds a frame
        // (trees; the molecule's 1 001 leaves take 20 s): each as one group under its box otherwise.
        const std::filesystem::path dir = std::filesystem::path(HART_SOURCE_DIR) / "tests" / "scenes" / "lp";
        const auto [w, h] = sized(kLipschitzPruningWidth, kLipschitzPruningHeight);
        for (const char* name : {"trees", "molecule"}) {
            plan.scenes.push_back(loadScene(dir / (std::string(name) + ".json")));
            const bool bruteForce = std::string_view(name) == "trees";
            addCases(plan, plan.scenes.size() - 1, {"default"},
                     orDefault(request.axes.bounds, bruteForce ? std::vector<std::string>{"none", "scene"} : std::vector<std::string>{"scene"}),
                     orDefault(request.axes.bvh, kNoBvh), orDefault(request.axes.traversal, {"pruned", "ray"}), w, h);
        }
    } else {
        badRequest("--suite " + plan.suite + ": expected paper, quick, scaling or csg");
    }
    return plan;
}

// Each case once per relaxation and trace path, the variants of one configuration side by side.
// Ray culling ignores the relaxation, so it runs once, unrelaxed. path=auto becomes the path
// hart render's --path auto would take for the case (once, where that path is listed too).
void expandVariants(BenchPlan& plan, const std::vector<float>& relaxations, const std::vector<std::string>& paths) {
    std::vector<BenchCase> cases;
    for (const BenchCase& c : plan.cases) {
        const bool ray = c.traversal == "ray";
        const std::size_t first = cases.size();
        for (float relaxation : relaxations) {
            for (const std::string& path : paths) {
                const std::string resolved = path != "auto" ? path
                    : optionName(chooseTracePath(ray ? Traversal::Ray : Traversal::Pruned, plan.scenes[c.scene].objects.size()));
                const char* skip = ray && relaxation != relaxations.front() ? kSkipRelaxedRay
                                 : resolved == "tiled" && !ray             ? kSkipTiledQueries
                                 : std::any_of(cases.begin() + static_cast<std::ptrdiff_t>(first), cases.end(),
                                               [&](const BenchCase& k) { return k.path == resolved && k.relaxation == (ray ? 0.0f : relaxation); })
                                     ? kSkipAutoListed
                                     : nullptr;
                if (skip) {
                    ++plan.skipped[skip];
                    continue;
                }
                cases.push_back(c);
                cases.back().relaxation = ray ? 0.0f : relaxation;
                cases.back().path = resolved;
            }
        }
    }
    plan.cases = std::move(cases);
}

// Each case of a scene with a CSG group once per pruning, side by side (the csg suite: the whole
// tree and the grid); the others once, as pruning changes nothing without a group.
void expandPruning(BenchPlan& plan, const std::vector<std::string>& prunings) {
    std::vector<BenchCase> cases;
    for (const BenchCase& c : plan.cases) {
        if (!plan.scenes[c.scene].hasGroups()) {
            cases.push_back(c);
            continue;
        }
        for (const std::string& pruning : prunings) {
            cases.push_back(c);
            cases.back().csgPruning = pruning;
        }
    }
    plan.cases = std::move(cases);
}

} // namespace

BenchPlan makeBenchPlan(const BenchPlanRequest& request) {
    BenchPlan plan = makeSuitePlan(request);
    if (request.maxObjects > 0) {
        std::erase_if(plan.cases, [&](const BenchCase& c) { return plan.scenes[c.scene].objects.size() > request.maxObjects; });
        if (plan.cases.empty()) badRequest("--max-objects " + std::to_string(request.maxObjects) + ": every scene of the plan has more objects");
    }
    expandVariants(plan, request.axes.relaxation.empty() ? std::vector<float>{0.0f} : request.axes.relaxation,
                   orDefault(request.axes.path, {"fragment"}));
    expandPruning(plan, orDefault(request.axes.csgPruning, plan.suite == "csg" ? std::vector<std::string>{"none", "grid"}
                                                                                  : std::vector<std::string>{"grid"}));
    if (plan.cases.empty()) {
        std::string why;
        for (const auto& [reason, count] : plan.skipped) why += (why.empty() ? "" : "; ") + reason;
        badRequest("--configs: no case to run (" + (why.empty() ? std::string("the axes list no traversal") : why) +
                   "); add traversal=ray, or a traversal of paper, pruned or nearest with path=fragment or compute");
    }
    refuseRepeatedIds(plan);
    return plan;
}

std::vector<BenchFloorCase> benchFloorCases(const BenchPlan& plan) {
    std::vector<BenchFloorCase> floors;
    std::set<std::tuple<std::uint32_t, std::uint32_t, std::string>> seen;
    for (const BenchCase& c : plan.cases) {
        const std::string path = floorPathOf(c.path);
        if (!seen.insert({c.width, c.height, path}).second) continue;
        for (const char* pass : {"constant", "rays"}) floors.push_back({c.scene, c.camera, c.width, c.height, path, pass});
    }
    return floors;
}

} // namespace hart
