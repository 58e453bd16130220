// `--bounds auto`: the early-out bound of every object chosen for the user, per
// primitive type, by a cost model evaluated on small counting renders of the actual view.
//
// The model prices a frame from its per-pixel counters: kMarchStepCost per march step,
// kBoundEvaluationCost per bound evaluation or BVH node visit, and each SDF evaluation at its
// type's PrimitiveInfo::evaluationCost (counted on the device as PixelCost::sdfWork). The unit is
// one evaluation of a typical analytic primitive. The constants were fitted by
// tools/fit-eval-costs.py to the brute-force cases of a `hart bench --suite paper` run on
// lavapipe (36 cases, median error 3%), so SIMD divergence is in them on average. The choice rests
// on counters only, never on timing: the same scene, view and device always get the same bounds,
// hence the same image.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "accel/bvh_builder.h"
#include "gpu/gpu_context.h"
#include "accel/object_bounds.h"
#include "scene/scene.h"
#include "render/trace_pipeline.h"

namespace hart {

// Fitted by tools/fit-eval-costs.py (see above), in evaluations of a typical analytic primitive.
inline constexpr double kMarchStepCost = 0.81;
inline constexpr double kBoundEvaluationCost = 0.79; // also charged per BVH node visit (a bound test)

// The view the choice is made for: the camera and the image size it will be rendered at.
struct CalibrationView {
    const Camera* camera = nullptr;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

struct AutoBoundsChoice {
    struct TypeChoice {
        PrimitiveType type;
        BoundKind bound;
        std::uint32_t objects;          // objects of this type
    };
    std::vector<TypeChoice> perType;    // in the order they were decided (most SDF work first)
    double modelledCost = 0.0;          // of the choice, per pixel, in the model's unit
    double modelledCostWithoutBounds = 0.0;
    std::uint32_t calibrationWidth = 0; // the counting renders' size (0: none were needed)
    std::uint32_t calibrationHeight = 0;
    std::uint32_t calibrationRenders = 0;
    std::string reason;                 // why no renders were needed, when none were
};

// The modelled cost per pixel of a counted frame.
double modelledFrameCost(std::span<const gpu::PixelCost> costs);

// Chooses each object's early-out bound (written into scene.objects[i].bound) by coordinate
// descent over primitive types: all start without a bound; then, type by type in order of SDF
// work, sphere and box are tried and the cheapest of the three is kept. `bounds` must hold both
// bounds of every object. Ray culling evaluates objects without their early out (only its rare
// full-list fallback step uses it), so for Traversal::Ray every object gets none without rendering.
// The calibration renders evaluate CSG groups as the frames will (csgPruning).
AutoBoundsChoice chooseAutoBounds(const GpuContext& gpu, Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh,
                                  Traversal traversal, const CalibrationView& view, CsgPruning csgPruning = CsgPruning::Grid);

nlohmann::json toJson(const AutoBoundsChoice& choice);

} // namespace hart
