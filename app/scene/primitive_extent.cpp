#include "scene/primitive_extent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "scene/csg.h"
#include "scene/object_transform.h"

namespace hart {
namespace {

// The power-8 Mandelbulb set lies within |p| <= 2^(1/7) ~= 1.104 (gpu::kMandelbulbSetRadius): beyond it |w| >= |p| > 2^(1/7)
// gives |w^8 + p| >= |w| (|w|^7 - 1) with |w|^7 - 1 > 1, so the orbit grows geometrically and
// escapes (the trig-free power keeps |w^8| = |w|^8). 1.25 adds room for hits the 10-iteration
// distance estimate reports within the hit epsilon outside the set: conservative, not tight.
constexpr float kMandelbulbBound = 1.25f;

// Vertex distance over apothem of a regular hexagon: 1 / cos 30 deg = 2 / sqrt(3).
constexpr float kHexCircumOverApothem = 1.15470054f;

Aabb symmetric(const glm::vec3& half) { return {-half, half}; }

void requireParamCount(PrimitiveType type, std::span<const float> params) {
    const PrimitiveInfo& info = primitiveInfo(type);
    if (params.size() != info.params.size()) {
        throw std::invalid_argument(std::string(info.name) + ": expected " + std::to_string(info.params.size()) +
                                    " parameters, got " + std::to_string(params.size()));
    }
}

float coneBaseRadius(float halfAngleDegrees, float height) {
    return height * std::tan(glm::radians(halfAngleDegrees));
}

// The bevel box's farthest surface point from its centre (sdBevelBox: a rounded rectangle of
// half extents h and corner radii r_i in xz, extruded to half height hy with caps rounded by e).
// Its section at 2D distance c inside the rectangle's edge reaches rho(c) from the axis: the
// corner arc, |h - r| + r + c, while c >= -r, then the sharp corner |h + c|. The profile in
// (c, |y|) is the side c = 0 up to |y| = hy - e, the cap |y| = hy from c = -e inwards, and the
// quarter circle of radius e joining them. The circle is sampled, plus the most the radius can
// grow between samples ((1 + sqrt 2) e per radian), so the result is an upper bound within about
// 0.1% of e of the true one.
float bevelBoxBoundingRadius(std::span<const float> p) {
    const glm::vec2 h(p[0], p[2]);
    const float hy = p[1], e = p[3];
    const auto rho = [&](float c) {
        float most = 0.0f;
        for (std::size_t i = 4; i < 8; ++i) {
            const float r = p[i];
            most = std::max(most, c >= -r ? glm::length(h - r) + r + c : glm::length(h + c));
        }
        return most;
    };
    const auto radius = [&](float c, float y) { return std::sqrt(rho(c) * rho(c) + y * y); };
    float most = std::max(radius(0.0f, hy - e), radius(-e, hy));
    constexpr int kArcSamples = 2048;
    constexpr float kQuarterTurn = 1.5707964f;
    for (int k = 0; k <= kArcSamples; ++k) {
        const float theta = kQuarterTurn * static_cast<float>(k) / kArcSamples;
        most = std::max(most, radius(-e + e * std::cos(theta), hy - e + e * std::sin(theta)));
    }
    const float slack = (1.0f + std::sqrt(2.0f)) * e * 0.5f * kQuarterTurn / kArcSamples;
    return std::min(most + slack, glm::length(glm::vec3(p[0], p[1], p[2])));
}

} // namespace

Aabb primitiveObjectAabb(PrimitiveType type, std::span<const float> params) {
    requireParamCount(type, params);
    const auto p = [&](std::size_t i) { return params[i]; };
    switch (type) {
    case PrimitiveType::Sphere: return symmetric(glm::vec3(p(0)));
    case PrimitiveType::Box:
    case PrimitiveType::RoundBox:   // outer half extents; the rounding only cuts corners away
    case PrimitiveType::BoxFrame:   // every bar of sdBoxFrame lies inside |p| <= b, corners on it
        return symmetric({p(0), p(1), p(2)});
    case PrimitiveType::Torus: return symmetric({p(0) + p(1), p(1), p(0) + p(1)});
    case PrimitiveType::Link: {
        // A torus (major r1, minor r2) around z, its halves pulled apart by le along y.
        const float ring = p(1) + p(2);
        return symmetric({ring, p(0) + ring, p(2)});
    }
    case PrimitiveType::Capsule: return {{-p(1), -p(1), -p(1)}, {p(1), p(0) + p(1), p(1)}};
    case PrimitiveType::CappedCylinder: return symmetric({p(1), p(0), p(1)});
    case PrimitiveType::Cone: {
        const float base = coneBaseRadius(p(0), p(1));
        return {{-base, -p(1), -base}, {base, 0.0f, base}};
    }
    case PrimitiveType::Octahedron: return symmetric(glm::vec3(p(0)));
    case PrimitiveType::Pyramid: return {{-0.5f, 0.0f, -0.5f}, {0.5f, p(0), 0.5f}};
    case PrimitiveType::HexPrism:
        // sdHexPrism folds onto the flat edge y = r, |x| <= r/sqrt(3): flats at y = +-r, vertices on the x axis.
        return symmetric({p(0) * kHexCircumOverApothem, p(0), p(1)});
    case PrimitiveType::Mandelbulb: return symmetric(glm::vec3(kMandelbulbBound));
    case PrimitiveType::BevelBox: return symmetric({p(0), p(1), p(2)}); // roundings only cut edges away
    case PrimitiveType::Csg: break;
    }
    throw std::invalid_argument("unknown primitive type " + std::to_string(static_cast<std::uint32_t>(type)));
}

float primitiveBoundingRadius(PrimitiveType type, std::span<const float> params) {
    requireParamCount(type, params);
    const auto p = [&](std::size_t i) { return params[i]; };
    switch (type) {
    case PrimitiveType::Sphere: return p(0);
    case PrimitiveType::Box:
    case PrimitiveType::BoxFrame:   // the corners b lie on the surface
        return glm::length(glm::vec3(p(0), p(1), p(2)));
    case PrimitiveType::RoundBox: {
        // Points within r of the inner box b - r; the farthest lies r beyond its corner, along the
        // corner's direction. An edge radius above a half extent leaves only the |b| bound.
        const glm::vec3 outer(p(0), p(1), p(2));
        const float radius = p(3);
        if (radius > std::min({outer.x, outer.y, outer.z})) return glm::length(outer);
        return glm::length(outer - radius) + radius;
    }
    case PrimitiveType::Torus: return p(0) + p(1);
    case PrimitiveType::Link:
        // |p|^2 = (rho + le)^2 + z^2 on the upper half, largest on the y axis: rho = r1 + r2, z = 0.
        return p(0) + p(1) + p(2);
    case PrimitiveType::Capsule: return p(0) + p(1);   // top of the upper cap
    case PrimitiveType::CappedCylinder: return std::sqrt(p(0) * p(0) + p(1) * p(1));   // rim
    case PrimitiveType::Cone: return p(1) / std::cos(glm::radians(p(0)));   // base rim, apex at origin
    case PrimitiveType::Octahedron: return p(0);
    case PrimitiveType::Pyramid: return std::max(p(0), std::sqrt(0.5f));   // apex or base corner
    case PrimitiveType::HexPrism: {
        const float vertex = p(0) * kHexCircumOverApothem;
        return std::sqrt(vertex * vertex + p(1) * p(1));   // a vertex of an end cap
    }
    case PrimitiveType::Mandelbulb: return kMandelbulbBound;
    case PrimitiveType::BevelBox: return bevelBoxBoundingRadius(params);
    case PrimitiveType::Csg: break;
    }
    throw std::invalid_argument("unknown primitive type " + std::to_string(static_cast<std::uint32_t>(type)));
}

std::optional<float> primitiveInnerRadius(PrimitiveType type, std::span<const float> params) {
    requireParamCount(type, params);
    switch (type) {
    case PrimitiveType::Sphere: return params[0];
    case PrimitiveType::Box:
    case PrimitiveType::BevelBox: return std::min({params[0], params[1], params[2]});
    case PrimitiveType::RoundBox: { // an edge radius above a half extent is no longer a rounded box
        const float smallest = std::min({params[0], params[1], params[2]});
        if (params[3] <= smallest) return smallest;
        return std::nullopt;
    }
    default: return std::nullopt;
    }
}

Aabb objectLocalAabb(const SceneObject& object) {
    return object.isGroup() ? csgGroupAabb(object) : primitiveObjectAabb(object.type, object.params);
}

float objectBoundingRadius(const SceneObject& object) {
    return object.isGroup() ? farthestCornerRadius(csgGroupAabb(object)) : primitiveBoundingRadius(object.type, object.params);
}

float farthestCornerRadius(const Aabb& box) { return glm::length(glm::max(glm::abs(box.min), glm::abs(box.max))); }

Aabb worldAabb(const SceneObject& object) { return transformedAabb(objectLocalAabb(object), object); }

Aabb transformedAabb(const Aabb& local, const SceneObject& object) {
    const glm::mat3 rotation = objectRotation(object.rotationDegrees);
    const glm::vec3 centre = 0.5f * (local.min + local.max);
    const glm::vec3 half = 0.5f * (local.max - local.min);
    // Half extent of a rotated box along world axis i is sum_j |R_ij| half_j.
    glm::mat3 absRotation;
    for (int column = 0; column < 3; ++column) absRotation[column] = glm::abs(rotation[column]);
    const glm::vec3 worldCentre = object.position + object.scale * (rotation * centre);
    const glm::vec3 worldHalf = object.scale * (absRotation * half);
    return {worldCentre - worldHalf, worldCentre + worldHalf};
}

} // namespace hart
