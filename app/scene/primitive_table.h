// The primitive catalogue: names, parameter lists and valid ranges of every SDF type.
// Type ids are shared with GLSL through shaders/gpu_types.h; distance formulas live only in
// shaders/sdf_primitives.glsl.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "shaders/gpu_types.h"

namespace hart {

enum class PrimitiveType : std::uint32_t {
    Sphere = gpu::kPrimSphere,
    Box = gpu::kPrimBox,
    RoundBox = gpu::kPrimRoundBox,
    BoxFrame = gpu::kPrimBoxFrame,
    Torus = gpu::kPrimTorus,
    Link = gpu::kPrimLink,
    Capsule = gpu::kPrimCapsule,
    CappedCylinder = gpu::kPrimCappedCylinder,
    Cone = gpu::kPrimCone,
    Octahedron = gpu::kPrimOctahedron,
    Pyramid = gpu::kPrimPyramid,
    HexPrism = gpu::kPrimHexPrism,
    Mandelbulb = gpu::kPrimMandelbulb,
    BevelBox = gpu::kPrimBevelBox,
    // Not a primitive: a CSG group (SceneObject::children, scene/csg.h). Not in allPrimitives().
    Csg = gpu::kPrimCsg,
};

// A parameter is valid when lower < value (or <= when lowerInclusive) and value < upper.
struct ParamSpec {
    std::string_view name;
    float lower;
    bool lowerInclusive;
    float upper;
};

struct PrimitiveInfo {
    PrimitiveType type;
    std::string_view name;               // the scene-file spelling, e.g. "box_frame"
    std::span<const ParamSpec> params;   // in the order the scene file lists them
    std::string_view description;        // one line for the scene-format docs
    // Time of one evaluation of this SDF (with the object transform) relative to a typical analytic
    // primitive's, fitted on lavapipe by tools/fit-eval-costs.py. Only `--bounds auto` reads it.
    float evaluationCost;
};

std::span<const PrimitiveInfo> allPrimitives();
const PrimitiveInfo& primitiveInfo(PrimitiveType type);
std::optional<PrimitiveType> findPrimitive(std::string_view name);

} // namespace hart
