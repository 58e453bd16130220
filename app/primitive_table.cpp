#include "primitive_table.h"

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

// Indexed by type id; the static_assert below keeps it in step with gpu_types.h.
constexpr std::array<PrimitiveInfo, gpu::kPrimCount> kPrimitives{{
    {PrimitiveType::Sphere, "sphere", kSphere, "sphere at the origin"},
    {PrimitiveType::Box, "box", kBox, "box centred at the origin, half extents"},
    {PrimitiveType::RoundBox, "round_box", kRoundBox, "box with edges rounded by radius, outer half extents"},
    {PrimitiveType::BoxFrame, "box_frame", kBoxFrame, "edges of a box (IQ's sdBoxFrame), half extents and edge thickness"},
    {PrimitiveType::Torus, "torus", kTorus, "torus in the xz plane"},
    {PrimitiveType::Link, "link", kLink, "chain link (IQ's sdLink): le, r1, r2, elongated along y"},
    {PrimitiveType::Capsule, "capsule", kCapsule, "vertical capsule, segment from y = 0 to y = height"},
    {PrimitiveType::CappedCylinder, "capped_cylinder", kCappedCylinder, "cylinder along y, centred at the origin"},
    {PrimitiveType::Cone, "cone", kCone, "cone, apex at the origin, base disc at y = -height"},
    {PrimitiveType::Octahedron, "octahedron", kOctahedron, "octahedron (IQ's exact version), vertices at +-size on each axis"},
    {PrimitiveType::Pyramid, "pyramid", kPyramid, "square pyramid, unit base on y = 0 centred at the origin, apex at y = height"},
    {PrimitiveType::HexPrism, "hex_prism", kHexPrism, "hexagonal prism along z (IQ's sdHexPrism), apothem radius, closed caps"},
    {PrimitiveType::Mandelbulb, "mandelbulb", {}, "power-8 Mandelbulb (IQ's trig-free form), radius about 1.2"},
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

const PrimitiveInfo& primitiveInfo(PrimitiveType type) { return kPrimitives.at(static_cast<std::size_t>(type)); }

std::optional<PrimitiveType> findPrimitive(std::string_view name) {
    for (const PrimitiveInfo& info : kPrimitives) {
        if (info.name == name) return info.type;
    }
    return std::nullopt;
}

} // namespace hart
