#include "render/auto_bounds.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/renderer.h"
#include "render/scene_setup.h"
#include "scene/csg.h"

namespace hart {
namespace {

// Counting renders are small: at most this many pixels a side, and fewer for large brute-force
// scenes, so that pixels x objects evaluated per step stays near kCalibrationWork.
constexpr std::uint32_t kCalibrationMaxSide = 160;
constexpr std::uint32_t kCalibrationMinSide = 16;
constexpr double kCalibrationWork = 4.0e7;
// Objects a distance query through a BVH evaluates per step, for sizing its calibration.
constexpr double kObjectsPerBvhQuery = 32.0;

std::uint32_t scaledSide(std::uint32_t side, double scale) {
    return std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(side * scale)));
}

} // namespace

double modelledFrameCost(std::span<const gpu::PixelCost> costs) {
    if (costs.empty()) return 0.0;
    double total = 0.0;
    for (const gpu::PixelCost& c : costs) {
        total += kMarchStepCost * c.steps + kBoundEvaluationCost * (c.boundEvals + c.nodesVisited) +
                 static_cast<double>(c.sdfWork) / gpu::kEvaluationCostScale;
    }
    return total / static_cast<double>(costs.size());
}

AutoBoundsChoice chooseAutoBounds(const GpuContext& gpu, Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh,
                                  Traversal traversal, const CalibrationView& view, CsgPruning csgPruning) {
    AutoBoundsChoice choice;
    for (SceneObject& object : scene.objects) object.bound = BoundKind::None;

    // Types with their object counts, most SDF work first (ties by type id: deterministic).
    std::map<PrimitiveType, std::uint32_t> counts;
    std::map<PrimitiveType, double> work; // evaluation cost of all of the type's objects
    for (const SceneObject& object : scene.objects) {
        ++counts[object.type];
        work[object.type] += objectEvaluationCost(object);
    }
    for (const auto& [type, count] : counts) choice.perType.push_back({type, BoundKind::None, count});
    std::stable_sort(choice.perType.begin(), choice.perType.end(), [&](const auto& a, const auto& b) { return work[a.type] > work[b.type]; });
    if (traversal == Traversal::Ray) {
        choice.reason = "ray culling evaluates objects without their early out";
        return choice;
    }
    if (scene.objects.empty()) {
        choice.reason = "no objects";
        return choice;
    }
    if (!view.camera || view.width == 0 || view.height == 0) throw std::invalid_argument("chooseAutoBounds: no view");

    const double objectsPerStep = traversal == Traversal::Linear ? static_cast<double>(scene.objects.size())
                                                                 : std::min<double>(kObjectsPerBvhQuery, static_cast<double>(scene.objects.size()));
    const double longSide = std::max(view.width, view.height);
    // At most the view's own size, so a view smaller than kCalibrationMinSide renders at its size.
    const double side = std::min(longSide, std::max<double>(kCalibrationMinSide,
                                                            std::min<double>(kCalibrationMaxSide, std::sqrt(kCalibrationWork / objectsPerStep))));
    const double scale = side / longSide;
    choice.calibrationWidth = scaledSide(view.width, scale);
    choice.calibrationHeight = scaledSide(view.height, scale);

    Renderer renderer(gpu, scene, bounds, bvh, kTileListBudgetBytes, csgPruning);
    const TraceVariant counting{.shading = Shading::Paper, .recordCost = true, .traversal = traversal};
    const auto cost = [&] {
        renderer.updateObjects(bounds, bvh);
        ++choice.calibrationRenders;
        const FrameResult frame = renderer.render(*view.camera, choice.calibrationWidth, choice.calibrationHeight, counting, false);
        return modelledFrameCost(frame.costs);
    };
    const auto assign = [&](PrimitiveType type, BoundKind kind) {
        for (SceneObject& object : scene.objects) {
            if (object.type == type) object.bound = kind;
        }
    };

    choice.modelledCostWithoutBounds = choice.modelledCost = cost();
    for (AutoBoundsChoice::TypeChoice& t : choice.perType) {
        for (const BoundKind kind : {BoundKind::Sphere, BoundKind::Box}) {
            assign(t.type, kind);
            if (const double c = cost(); c < choice.modelledCost) {
                choice.modelledCost = c;
                t.bound = kind;
            }
        }
        assign(t.type, t.bound);
    }
    return choice;
}

nlohmann::json toJson(const AutoBoundsChoice& choice) {
    nlohmann::json types = nlohmann::json::object();
    for (const AutoBoundsChoice::TypeChoice& t : choice.perType) types[std::string(objectTypeName(t.type))] = optionName(t.bound);
    nlohmann::json j{{"per_type", types},
                     {"modelled_cost", choice.modelledCost},
                     {"modelled_cost_without_bounds", choice.modelledCostWithoutBounds},
                     {"calibration_renders", choice.calibrationRenders},
                     {"calibration_size", std::to_string(choice.calibrationWidth) + "x" + std::to_string(choice.calibrationHeight)}};
    if (!choice.reason.empty()) j["reason"] = choice.reason;
    return j;
}

} // namespace hart
