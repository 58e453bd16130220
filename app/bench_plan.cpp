#include "bench_plan.h"

#include <sstream>
#include <stdexcept>

#include "paper_scenes.h"
#include "random_scene.h"
#include "scene_json.h"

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

void addCases(BenchPlan& plan, std::size_t scene, const std::vector<std::string>& cameras,
              const std::vector<std::string>& bounds, std::uint32_t width, std::uint32_t height) {
    for (const std::string& camera : cameras) {
        for (const std::string& b : bounds) plan.cases.push_back({scene, camera, b, width, height});
    }
}

std::vector<std::string> cameraNames(const Scene& scene) {
    std::vector<std::string> names;
    for (const Camera& c : scene.cameras) names.push_back(c.name);
    return names;
}

} // namespace

std::string BenchCase::id(const std::vector<Scene>& scenes) const {
    return scenes.at(scene).name + "-" + camera + "-" + bounds + "-" + std::to_string(width) + "x" + std::to_string(height);
}

BenchConfigAxes parseConfigAxes(const std::string& text) {
    BenchConfigAxes axes;
    for (const std::string& word : splitList(text, ' ')) {
        const std::size_t eq = word.find('=');
        if (eq == std::string::npos) throw std::runtime_error("--configs " + word + ": expected key=value,value (e.g. bounds=none,box)");
        const std::string key = word.substr(0, eq);
        const std::vector<std::string> values = splitList(word.substr(eq + 1), ',');
        if (values.empty()) throw std::runtime_error("--configs " + word + ": no values after '='");
        if (key != "bounds") throw std::runtime_error("--configs " + word + ": unknown key " + key + " (expected bounds)");
        for (const std::string& v : values) {
            if (v != "none" && v != "sphere" && v != "box" && v != "scene") {
                throw std::runtime_error("--configs " + word + ": bounds " + v + " is not one of none, sphere, box, scene");
            }
        }
        axes.bounds = values;
    }
    return axes;
}

BenchPlan makeBenchPlan(const BenchPlanRequest& request) {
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
            addCases(plan, plan.scenes.size() - 1, cameraNames(s), request.axes.bounds.empty() ? std::vector<std::string>{"scene"} : request.axes.bounds, w, h);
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
            const std::vector<std::string> defaultBounds = bvhScene ? std::vector<std::string>{"none"} : kAllBounds;
            addCases(plan, i, {"close", "normal"}, request.axes.bounds.empty() ? defaultBounds : request.axes.bounds, w, h);
        }
    } else if (plan.suite == "quick") {
        // Seconds in total: enough to exercise every output for tests.
        std::vector<Scene> all = paperScenes();
        plan.scenes.push_back(*findPaperScene(all, "link"));
        plan.scenes.push_back(*findPaperScene(all, "low"));
        const auto [w, h] = sized(64, 64);
        const std::vector<std::string> bounds = request.axes.bounds.empty() ? std::vector<std::string>{"none", "box"} : request.axes.bounds;
        addCases(plan, 0, {"close"}, bounds, w, h);
        addCases(plan, 1, {"normal"}, bounds, w, h);
    } else if (plan.suite == "scaling") {
        // Random non-overlapping scenes of growing size at constant density.
        const auto [w, h] = sized(256, 256);
        for (std::size_t count : {16u, 64u, 256u, 1024u}) {
            plan.scenes.push_back(randomScene({.count = count, .seed = 1, .layout = RandomSceneOptions::Layout::Uniform, .nonOverlapping = true}));
            addCases(plan, plan.scenes.size() - 1, {"main"}, request.axes.bounds.empty() ? std::vector<std::string>{"sphere"} : request.axes.bounds, w, h);
        }
    } else {
        throw std::runtime_error("--suite " + plan.suite + ": expected paper, quick or scaling");
    }
    return plan;
}

} // namespace hart
