#include "scene/primitive_table.h"

#include <array>
#include <limits>

namespace hart {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

constexpr ParamSpec positive(std::string_view name) { return {name, 0.0f, false, kInf}; }
constexpr ParamSpec nonNegative(std::string_view name) { return {name, 0.0f, true, kInf}; }

constexpr std::array kSphere{positive("radius")};
constexpr std::array kBox{positive("half_x"), positive("half_y"), positive("half_z")};
constexpr std::array kRoundBox{positive("half_x"), positive("half_y"), positive("half_z"), nonNegative("radius")};
constexpr std::array kBoxFrame{positive("half_x"), positive("half_y"), positive("half_z"), positive("edge")};
constexpr std::array kTorus{positive("major_radius"), positive("minor_radius")};
constexpr std::array kLink{nonNegative("half_length"), positive("major_radius"), positive("minor_radius")};
constexpr std::array kCapsule{nonNegative("height"), positive("radius")};
constexpr std::array kCappedCylinder{positive("half_height"), positive("radius")};
constexpr std::array kCone{ParamSpec{"half_angle_degrees", 0.0f, false, 90.0f}, positive("height")};
constexpr std::array kOctahedron{positive("size")};
constexpr std::array kPyramid{positive("height")};
constexpr std::array kHexPrism{positive("radius"), positive("half_depth")};
constexpr std::array kBevelBox{positive("half_x"), positive("half_y"), positive("half_z"), nonNegative("edge_radius"),
                               nonNegative("corner_px_pz"), nonNegative("corner_px_nz"), nonNegative("corner_nx_pz"),
                               nonNegative("corner_nx_nz")};

// Indexed by type id; the static_assert below keeps it in step with gpu_types.h. The last column,
// evaluationCost, is fitted by tools/fit-eval-costs.py for the paper's six shapes; the other
// analytic primitives are similar few-instruction formulas and get 1 (the unit), unmeasured.
constexpr std::array<PrimitiveInfo, gpu::kPrimCount> kPrimitives{{
    {PrimitiveType::Sphere, "sphere", kSphere, "sphere at the origin", 1.0f},
    {PrimitiveType::Box, "box", kBox, "box centred at the origin, half extents", 1.0f},
    {PrimitiveType::RoundBox, "round_box", kRoundBox, "box with edges rounded by radius, outer half extents", 1.0f},
    {PrimitiveType::BoxFrame, "box_frame", kBoxFrame, "edges of a box (IQ's sdBoxFrame), half extents and edge thickness", 0.89f},
    {PrimitiveType::Torus, "torus", kTorus, "torus in the xz plane", 1.0f},
    {PrimitiveType::Link, "link", kLink, "chain link (IQ's sdLink): le, r1, r2, elongated along y", 0.90f},
    {PrimitiveType::Capsule, "capsule", kCapsule, "vertical capsule, segment from y = 0 to y = height", 1.0f},
    {PrimitiveType::CappedCylinder, "capped_cylinder", kCappedCylinder, "cylinder along y, centred at the origin", 1.0f},
    {PrimitiveType::Cone, "cone", kCone, "cone, apex at the origin, base disc at y = -height", 1.0f},
    {PrimitiveType::Octahedron, "octahedron", kOctahedron, "octahedron (IQ's exact version), vertices at +-size on each axis", 1.00f},
    {PrimitiveType::Pyramid, "pyramid", kPyramid, "square pyramid, unit base on y = 0 centred at the origin, apex at y = height", 1.06f},
    {PrimitiveType::HexPrism, "hex_prism", kHexPrism, "hexagonal prism along z (IQ's sdHexPrism), apothem radius, closed caps", 1.15f},
    {PrimitiveType::Mandelbulb, "mandelbulb", {}, "power-8 Mandelbulb (IQ's trig-free form), radius about 1.2", 1.75f},
    {PrimitiveType::BevelBox, "bevel_box", kBevelBox,
     "box, half extents, its top and bottom edges rounded by edge_radius and its four edges along y by a radius each "
     "(at +x+z, +x-z, -x+z, -x-z): LipschitzPruning's box", 1.0f},
}};

constexpr bool idsMatchIndices() {
    for (std::size_t i = 0; i < kPrimitives.size(); ++i) {
        if (static_cast<std::size_t>(kPrimitives[i].type) != i) return false;
    }
    return true;
}
static_assert(idsMatchIndices(), "kPrimitives must be ordered by type id");

} // namespace

std::span<const PrimitiveInfo> allPrimitives() { return kPrimitives; }

const PrimitiveInfo& primitiveInfo(PrimitiveType type) { return kPrimitives.at(static_cast<std::size_t>(type)); } // throws for Csg

std::optional<PrimitiveType> findPrimitive(std::string_view name) {
    for (const PrimitiveInfo& info : kPrimitives) {
        if (info.name == name) return info.type;
    }
    return std::nullopt;
}

} // namespace hart
