#include "bench_plan.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "paper_scenes.h"
#include "random_scene.h"
#include "scene_json.h"
#include "trace_pipeline.h"

namespace hart {
namespace {

const std::vector<std::string> kAllBounds{"none", "sphere", "box"};

std::vector<std::string> splitList(const std::string& text, char separator) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, separator);) {
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

// Every camera x bounds x BVH configuration. The distance queries (paper, pruned, nearest) need a
// BVH, so "none" BVH runs them once as brute force; ray culling runs with or without one, and
// once per BVH whatever the bounds (it uses both of every object's bounds, not the early out).
void addCases(BenchPlan& plan, std::size_t scene, const std::vector<std::string>& cameras, const std::vector<std::string>& bounds,
              const std::vector<std::string>& bvhs, const std::vector<std::string>& traversals, std::uint32_t width,
              std::uint32_t height) {
    const bool withRay = std::find(traversals.begin(), traversals.end(), "ray") != traversals.end();
    for (const std::string& camera : cameras) {
        for (const std::string& bvh : bvhs) {
            std::vector<std::string> queries{"none"};
            if (bvh != "none") {
                queries.clear();
                for (const std::string& t : traversals) {
                    if (t != "ray") queries.push_back(t);
                }
            }
            for (const std::string& traversal : queries) {
                for (const std::string& b : bounds) plan.cases.push_back({scene, camera, b, bvh, traversal, width, height});
            }
            if (withRay) plan.cases.push_back({scene, camera, bounds.front(), bvh, "ray", width, height});
        }
    }
}

const std::vector<std::string> kNoBvh{"none"};
const std::vector<std::string> kAllBvh{"none", "sphere", "box"};
const std::vector<std::string> kAllTraversals{"paper", "pruned", "ray"};
const std::vector<std::string> kKnownTraversals{"paper", "pruned", "nearest", "ray"};

std::vector<std::string> orDefault(const std::vector<std::string>& axis, const std::vector<std::string>& fallback) {
    return axis.empty() ? fallback : axis;
}

void checkValues(const std::string& word, const std::string& key, const std::vector<std::string>& values,
                 const std::vector<std::string>& allowed) {
    for (const std::string& v : values) {
        if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
            std::string list;
            for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
            throw std::runtime_error("--configs " + word + ": " + key + " " + v + " is not one of " + list);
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
    std::string relaxPart;
    if (relaxation > 0.0f) {
        char text[32];
        std::snprintf(text, sizeof text, "-relax%g", static_cast<double>(relaxation));
        relaxPart = text;
    }
    return scenes.at(scene).name + "-" + camera + "-" + bounds + bvhPart + relaxPart + pathPart + "-" + std::to_string(width) + "x" + std::to_string(height);
}

BenchConfigAxes parseConfigAxes(const std::string& text) {
    BenchConfigAxes axes;
    for (const std::string& word : splitList(text, ' ')) {
        const std::size_t eq = word.find('=');
        if (eq == std::string::npos) throw std::runtime_error("--configs " + word + ": expected key=value,value (e.g. bounds=none,box)");
        const std::string key = word.substr(0, eq);
        const std::vector<std::string> values = splitList(word.substr(eq + 1), ',');
        if (values.empty()) throw std::runtime_error("--configs " + word + ": no values after '='");
        if (key == "bounds") {
            checkValues(word, key, values, {"none", "sphere", "box", "auto", "scene"});
            axes.bounds = values;
        } else if (key == "bvh") {
            checkValues(word, key, values, kAllBvh);
            axes.bvh = values;
        } else if (key == "traversal") {
            checkValues(word, key, values, kKnownTraversals);
            axes.traversal = values;
        } else if (key == "relaxation") {
            for (const std::string& v : values) {
                char* end = nullptr;
                const float w = std::strtof(v.c_str(), &end);
                if (end == v.c_str() || *end != '\0' || !(w >= 0.0f && w < 1.0f)) {
                    throw std::runtime_error("--configs " + word + ": relaxation " + v + " is not a number in [0, 1)");
                }
                axes.relaxation.push_back(w);
            }
        } else if (key == "path") {
            checkValues(word, key, values, {"fragment", "compute", "tiled", "auto"});
            axes.path = values;
        } else {
            throw std::runtime_error("--configs " + word + ": unknown key " + key + " (expected bounds, bvh, traversal, relaxation or path)");
        }
    }
    return axes;
}

namespace {

BenchPlan makeSuitePlan(const BenchPlanRequest& request) {
    BenchPlan plan;
    const auto sized = [&](std::uint32_t w, std::uint32_t h) {
        return std::pair{request.width ? request.width : w, request.height ? request.height : h};
    };
    if (!request.sceneFiles.empty()) {
        if (!request.suite.empty()) throw std::runtime_error("--suite and --scenes: give one or the other");
        plan.suite = "custom";
        for (const std::string& file : request.sceneFiles) {
            plan.scenes.push_back(loadScene(file));
            const Scene& s = plan.scenes.back();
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
        // the screen (about a quarter hit), as issues 4 and 7 ask; 10^5 for issue 7's target. Brute
        // force only while it finishes in seconds per frame.
        const auto [w, h] = sized(600, 600);
        for (std::size_t count : {16u, 64u, 256u, 1024u, 4096u, 16384u, 65536u, 100000u}) {
            plan.scenes.push_back(randomScene({.count = count, .seed = 1, .layout = RandomSceneOptions::Layout::Wall}));
            const std::vector<std::string> bvhs = count <= 256 ? std::vector<std::string>{"none", "box"} : std::vector<std::string>{"box"};
            addCases(plan, plan.scenes.size() - 1, {"main"}, orDefault(request.axes.bounds, {"none"}), orDefault(request.axes.bvh, bvhs),
                     orDefault(request.axes.traversal, {"pruned", "nearest", "ray"}), w, h);
        }
    } else {
        throw std::runtime_error("--suite " + plan.suite + ": expected paper, quick or scaling");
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
        std::vector<std::string> casePaths;
        for (const std::string& path : paths) {
            const std::string resolved = path != "auto" ? path
                : tracePathName(chooseTracePath(ray ? Traversal::Ray : Traversal::Pruned, plan.scenes[c.scene].objects.size()));
            if (resolved == "tiled" && !ray) continue; // tile lists serve ray culling only
            if (std::find(casePaths.begin(), casePaths.end(), resolved) == casePaths.end()) casePaths.push_back(resolved);
        }
        for (float relaxation : relaxations) {
            if (ray && relaxation != relaxations.front()) continue;
            for (const std::string& path : casePaths) {
                cases.push_back(c);
                cases.back().relaxation = ray ? 0.0f : relaxation;
                cases.back().path = path;
            }
        }
    }
    plan.cases = std::move(cases);
}

} // namespace

BenchPlan makeBenchPlan(const BenchPlanRequest& request) {
    BenchPlan plan = makeSuitePlan(request);
    expandVariants(plan, request.axes.relaxation.empty() ? std::vector<float>{0.0f} : request.axes.relaxation,
                   orDefault(request.axes.path, {"fragment"}));
    return plan;
}

} // namespace hart
