// Early-out bounds (object_bounds.h, numerical_bounds.h) must hold the whole surface: if one did
// not, the early out would step rays past geometry. Surface points are found by sphere tracing
// the renderer's own distance functions through the probe; bound distances come from the probe
// too (its sphere and box primitives), so no distance formula is written here.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "accel/distance_probe.h"
#include "accel/numerical_bounds.h"
#include "accel/object_bounds.h"
#include "scene/primitive_extent.h"

namespace hart {
namespace {

constexpr std::uint32_t kSeed = 20240603;
constexpr float kSurfaceEpsilon = 1e-4f;   // |d| below this is a surface point
constexpr float kContainSlack = 1e-4f;     // a surface point may lie that far outside (its own |d|)
constexpr float kDistanceSlack = 1e-5f;    // float rounding of two probe evaluations
constexpr float kMandelbulbAimRadius = 1.1f;

// 24 random bits per float: std::uniform_real_distribution differs between standard libraries.
float uniform(std::mt19937& rng, float lo, float hi) {
    const float unit = static_cast<float>(rng() >> 8) * 0x1p-24f;
    return lo + (hi - lo) * unit;
}

glm::vec3 uniformInBox(std::mt19937& rng, const glm::vec3& lo, const glm::vec3& hi) {
    return {uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
}

glm::vec3 uniformInBall(std::mt19937& rng, float radius) {
    for (;;) {
        const glm::vec3 p = uniformInBox(rng, glm::vec3(-1.0f), glm::vec3(1.0f));
        if (glm::dot(p, p) <= 1.0f && glm::dot(p, p) > 1e-6f) return radius * p;
    }
}

glm::vec3 uniformOnSphere(std::mt19937& rng) { return glm::normalize(uniformInBall(rng, 1.0f)); }

std::string describe(PrimitiveType type, const std::vector<float>& params) {
    std::ostringstream s;
    s << primitiveInfo(type).name << " [";
    for (std::size_t i = 0; i < params.size(); ++i) s << (i ? ", " : "") << params[i];
    s << "]";
    return s.str();
}

std::string describe(const glm::vec3& v) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

std::string describe(const ObjectBound& b) {
    return "sphere " + describe(b.sphereCentre) + " r " + std::to_string(b.sphereRadius) + ", box " + describe(b.boxMin) + " - " +
           describe(b.boxMax);
}

// Valid per the primitive table (lower < v, or <=, and v < upper): the generator must stay inside.
bool withinSpecs(PrimitiveType type, const std::vector<float>& params) {
    const auto specs = primitiveInfo(type).params;
    if (specs.size() != params.size()) return false;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ParamSpec& spec = specs[i];
        const bool aboveLower = spec.lowerInclusive ? params[i] >= spec.lower : params[i] > spec.lower;
        if (!aboveLower || !(params[i] < spec.upper)) return false;
    }
    return true;
}

// Random but sensible shapes: sizes 0.05..3; a round box's radius and a box frame's edge at most
// its smallest half extent; cone angles 5..75 degrees (a 75 degree cone of height 3 is 22 wide).
std::vector<float> randomParams(PrimitiveType type, std::mt19937& rng) {
    const auto size = [&] { return uniform(rng, 0.05f, 3.0f); };
    switch (type) {
    case PrimitiveType::Sphere: return {size()};
    case PrimitiveType::Box: return {size(), size(), size()};
    case PrimitiveType::RoundBox: {
        const float x = size(), y = size(), z = size();
        return {x, y, z, uniform(rng, 0.0f, std::min({x, y, z}))};
    }
    case PrimitiveType::BoxFrame: {
        const float x = size(), y = size(), z = size();
        return {x, y, z, uniform(rng, 0.05f, 1.0f) * std::min({x, y, z})};
    }
    case PrimitiveType::Torus: return {size(), size()};   // minor > major: a spindle torus, still valid
    case PrimitiveType::Link: return {uniform(rng, 0.0f, 3.0f), size(), size()};
    case PrimitiveType::Capsule: return {uniform(rng, 0.0f, 3.0f), size()};
    case PrimitiveType::CappedCylinder: return {size(), size()};
    case PrimitiveType::Cone: return {uniform(rng, 5.0f, 75.0f), size()};
    case PrimitiveType::Octahedron: return {size()};
    case PrimitiveType::Pyramid: return {uniform(rng, 0.05f, 5.0f)};
    case PrimitiveType::HexPrism: return {size(), size()};
    case PrimitiveType::Mandelbulb: return {};
    case PrimitiveType::BevelBox: {
        const float x = size(), y = size(), z = size();
        const float side = std::min(x, z);
        return {x, y, z, uniform(rng, 0.0f, std::min(side, y)), uniform(rng, 0.0f, side), uniform(rng, 0.0f, side), uniform(rng, 0.0f, side),
                uniform(rng, 0.0f, side)};
    }
    case PrimitiveType::Csg: break;
    }
    return {};
}

// The ends of each range, which random draws never hit exactly, and the paper's shapes.
std::vector<std::vector<float>> edgeCaseParams(PrimitiveType type) {
    switch (type) {
    case PrimitiveType::RoundBox: return {{1.0f, 0.5f, 2.0f, 0.0f}, {1.0f, 0.5f, 2.0f, 0.5f}, {0.7f, 0.7f, 0.7f, 0.7f}};
    case PrimitiveType::BoxFrame: return {{1.0f, 1.0f, 1.0f, 0.1f}, {1.0f, 0.5f, 2.0f, 0.5f}};
    case PrimitiveType::Torus: return {{1.0f, 0.25f}, {0.3f, 1.0f}};
    case PrimitiveType::Link: return {{0.0f, 1.0f, 0.25f}, {1.0f, 0.5f, 0.2f}};
    case PrimitiveType::Capsule: return {{0.0f, 1.0f}};
    case PrimitiveType::Cone: return {{5.0f, 3.0f}, {75.0f, 1.0f}};
    case PrimitiveType::Octahedron: return {{1.0f}};
    case PrimitiveType::Pyramid: return {{4.0f}, {0.05f}};
    case PrimitiveType::HexPrism: return {{1.0f, 0.5f}, {0.2f, 3.0f}};
    case PrimitiveType::BevelBox: return {{1.0f, 0.5f, 2.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.5f, 2.0f, 0.5f, 1.0f, 0.0f, 0.5f, 1.0f},
                                          {1.0f, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f}};   // edge = half: a ball
    default: return {};
    }
}

// Edge cases first, then random draws up to count in all.
std::vector<std::vector<float>> paramSets(PrimitiveType type, std::size_t count, std::uint32_t salt) {
    if (type == PrimitiveType::Mandelbulb) return {{}};
    std::mt19937 rng(kSeed + salt * 1000u + static_cast<std::uint32_t>(type));
    std::vector<std::vector<float>> sets = edgeCaseParams(type);
    if (sets.size() > count) sets.resize(count);
    while (sets.size() < count) sets.push_back(randomParams(type, rng));
    return sets;
}

// Where rays aim: the analytic box, grown by a tenth of its half extents so that a part poking
// out of it would still be hit; for the Mandelbulb, the ball of radius 1.1 (its set lies within
// kMandelbulbSetRadius, 1.104).
struct AimRegion {
    glm::vec3 centre{0.0f};
    glm::vec3 half{0.0f};
    bool ball = false;   // the ball of radius half.x around centre, not the box
};

AimRegion aimRegion(PrimitiveType type, std::span<const float> params) {
    if (!hasAnalyticBound(type)) return {.centre = glm::vec3(0.0f), .half = glm::vec3(kMandelbulbAimRadius), .ball = true};
    const Aabb box = primitiveObjectAabb(type, params);
    return {.centre = 0.5f * (box.min + box.max), .half = 0.55f * (box.max - box.min)};
}

struct TraceResult {
    std::vector<glm::vec3> surface;   // points with |d| < kSurfaceEpsilon
    std::size_t startedInside = 0;    // rays whose start, well outside the shape, had d < 0
};

// Sphere traces `rays` rays from random points on a sphere well outside the aim region towards
// random points inside it; each step is one probe call over every live ray.
TraceResult traceSurface(DistanceProbe& probe, PrimitiveType type, const std::vector<float>& params, std::size_t rays,
                         std::uint32_t salt) {
    const AimRegion aim = aimRegion(type, params);
    const float startRadius = 2.0f * glm::length(aim.half) + 0.5f;
    std::mt19937 rng(kSeed ^ (salt * 7919u + static_cast<std::uint32_t>(type)));
    std::vector<glm::vec3> origin(rays), direction(rays);
    for (std::size_t i = 0; i < rays; ++i) {
        origin[i] = aim.centre + startRadius * uniformOnSphere(rng);
        const glm::vec3 target = aim.centre + (aim.ball ? uniformInBall(rng, aim.half.x) : uniformInBox(rng, -aim.half, aim.half));
        direction[i] = glm::normalize(target - origin[i]);
    }
    std::vector<float> t(rays, 0.0f);
    std::vector<std::size_t> live(rays);
    for (std::size_t i = 0; i < rays; ++i) live[i] = i;

    TraceResult result;
    const float leaveDistance = 2.0f * startRadius;   // past the far side of the start sphere
    std::vector<glm::vec3> points;
    for (int step = 0; step < 600 && !live.empty(); ++step) {
        points.clear();
        for (std::size_t i : live) points.push_back(origin[i] + t[i] * direction[i]);
        const std::vector<float> d = probe.primitiveDistances(type, params, points);
        std::vector<std::size_t> next;
        for (std::size_t k = 0; k < live.size(); ++k) {
            const std::size_t i = live[k];
            if (!std::isfinite(d[k])) continue;
            if (step == 0 && d[k] < 0.0f) {
                ++result.startedInside;
                continue;
            }
            if (std::abs(d[k]) < kSurfaceEpsilon) {
                result.surface.push_back(points[k]);
                continue;
            }
            t[i] += d[k];
            if (t[i] <= leaveDistance) next.push_back(i);
        }
        live.swap(next);
    }
    return result;
}

// Counts surface points outside the bound's sphere or box, describing the worst of each.
struct Containment {
    std::size_t outsideSphere = 0, outsideBox = 0;
    float worstSphere = 0.0f, worstBox = 0.0f;   // how far outside (beyond the slack)
    std::string sphereExample, boxExample;
};

Containment checkContainment(const ObjectBound& bound, const std::vector<glm::vec3>& surface) {
    Containment c;
    for (const glm::vec3& p : surface) {
        const float sphereExcess = glm::length(p - bound.sphereCentre) - bound.sphereRadius;
        if (sphereExcess > kContainSlack) {
            ++c.outsideSphere;
            if (sphereExcess > c.worstSphere) {
                c.worstSphere = sphereExcess;
                c.sphereExample = describe(p) + " is " + std::to_string(sphereExcess) + " outside the sphere";
            }
        }
        const glm::vec3 excess = glm::max(bound.boxMin - p, p - bound.boxMax);
        const float boxExcess = std::max({excess.x, excess.y, excess.z});
        if (boxExcess > kContainSlack) {
            ++c.outsideBox;
            if (boxExcess > c.worstBox) {
                c.worstBox = boxExcess;
                c.boxExample = describe(p) + " is " + std::to_string(boxExcess) + " outside the box";
            }
        }
    }
    return c;
}

// The same bound scaled about its centres, for checking that a test can fail.
ObjectBound shrunk(const ObjectBound& bound, float factor) {
    const glm::vec3 centre = 0.5f * (bound.boxMin + bound.boxMax), half = 0.5f * (bound.boxMax - bound.boxMin);
    return {.sphereCentre = bound.sphereCentre, .sphereRadius = factor * bound.sphereRadius,
            .boxMin = centre - factor * half, .boxMax = centre + factor * half};
}

// At least a tenth of the rays aimed into the box must end on the surface (of 2000, the thinnest
// random box frames end 340 there, most shapes over 700). The Mandelbulb, a single shape with
// the least regular surface, gets more rays.
std::size_t raysFor(PrimitiveType type) { return type == PrimitiveType::Mandelbulb ? 8000 : 2000; }

void expectBoundHoldsSurface(DistanceProbe& probe, PrimitiveType type, const std::vector<float>& params, const ObjectBound& bound,
                             std::uint32_t salt) {
    const std::size_t rays = raysFor(type);
    const TraceResult trace = traceSurface(probe, type, params, rays, salt);
    const std::string shape = describe(type, params) + " with bound " + describe(bound);
    EXPECT_EQ(trace.startedInside, 0u) << shape << ": rays started inside the shape, far outside where they aim";
    EXPECT_GE(trace.surface.size(), rays / 10) << shape << ": too few surface points to test";
    const Containment c = checkContainment(bound, trace.surface);
    EXPECT_EQ(c.outsideSphere, 0u) << shape << ": " << c.sphereExample;
    EXPECT_EQ(c.outsideBox, 0u) << shape << ": " << c.boxExample;
    // The points reach the bound's extremes: a bound 10% smaller leaves some outside.
    // Only the origin-centred sphere is that tight; the one around the box's centre may touch
    // nothing (a capsule's).
    const Containment tooSmall = checkContainment(shrunk(bound, 0.9f), trace.surface);
    if (bound.sphereCentre == glm::vec3(0.0f)) {
        EXPECT_GT(tooSmall.outsideSphere, 0u) << shape << ": no surface point near the sphere";
    }
    EXPECT_GT(tooSmall.outsideBox, 0u) << shape << ": no surface point near the box";
}

// Bound distances from the probe's own sphere and box primitives, placed as the shader places them.
struct BoundDistances {
    std::vector<float> sphere, box;
};

BoundDistances boundDistances(DistanceProbe& probe, const ObjectBound& bound, const std::vector<glm::vec3>& points) {
    const glm::vec3 boxCentre = 0.5f * (bound.boxMin + bound.boxMax);
    const glm::vec3 boxHalf = 0.5f * (bound.boxMax - bound.boxMin);
    std::vector<glm::vec3> local(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) local[i] = points[i] - bound.sphereCentre;
    BoundDistances out;
    out.sphere = probe.primitiveDistances(PrimitiveType::Sphere, std::vector<float>{bound.sphereRadius}, local);
    for (std::size_t i = 0; i < points.size(); ++i) local[i] = points[i] - boxCentre;
    out.box = probe.primitiveDistances(PrimitiveType::Box, std::vector<float>{boxHalf.x, boxHalf.y, boxHalf.z}, local);
    return out;
}

// Half the points in the analytic box (many inside the shape), half in the box twice its size.
std::vector<glm::vec3> pointsAround(PrimitiveType type, std::span<const float> params, std::size_t count, std::mt19937& rng) {
    const Aabb box = primitiveObjectAabb(type, params);
    const glm::vec3 centre = 0.5f * (box.min + box.max), half = 0.5f * (box.max - box.min);
    std::vector<glm::vec3> points(count);
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 reach = (i % 2 == 0) ? half : 2.0f * half;
        points[i] = centre + uniformInBox(rng, -reach, reach);
    }
    return points;
}

struct DistanceCheck {
    std::size_t points = 0, inside = 0, sphereViolations = 0, boxViolations = 0;
    std::string sphereExample, boxExample;
};

void checkBoundDistances(DistanceProbe& probe, PrimitiveType type, const std::vector<float>& params, const ObjectBound& bound,
                         std::size_t count, std::uint32_t salt, DistanceCheck& check) {
    std::mt19937 rng(kSeed + 31u * salt + static_cast<std::uint32_t>(type));
    const std::vector<glm::vec3> points = pointsAround(type, params, count, rng);
    const std::vector<float> sdf = probe.primitiveDistances(type, params, points);
    const BoundDistances b = boundDistances(probe, bound, points);
    const auto example = [&](std::size_t i, float boundDistance) {
        return describe(type, params) + " at " + describe(points[i]) + ": bound " + std::to_string(boundDistance) + " > sdf " +
               std::to_string(sdf[i]) + " (" + describe(bound) + ")";
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
        ++check.points;
        if (sdf[i] < 0.0f) ++check.inside;
        if (!(b.sphere[i] <= sdf[i] + kDistanceSlack)) {
            if (check.sphereViolations++ == 0) check.sphereExample = example(i, b.sphere[i]);
        }
        if (!(b.box[i] <= sdf[i] + kDistanceSlack)) {
            if (check.boxViolations++ == 0) check.boxExample = example(i, b.box[i]);
        }
    }
}

std::vector<PrimitiveType> typesWhere(bool (*keep)(PrimitiveType)) {
    std::vector<PrimitiveType> types;
    for (const PrimitiveInfo& info : allPrimitives()) {
        if (keep(info.type)) types.push_back(info.type);
    }
    return types;
}

bool analytic(PrimitiveType type) { return hasAnalyticBound(type); }
bool everyType(PrimitiveType) { return true; }
// The bevel box's caps are rounded by offsetting its section's distance: where a vertical edge is
// rounded less than the caps, that offset is below the true distance (a bound, not exact).
bool exact(PrimitiveType type) { return analytic(type) && type != PrimitiveType::BevelBox; }

std::string typeName(const testing::TestParamInfo<PrimitiveType>& info) { return std::string(primitiveInfo(info.param).name); }

// The bounds the renderer gets for these shapes with the numerical estimator, through the same
// entry point (computeObjectBounds), one scene object per shape.
std::vector<ObjectBound> numericalBounds(const GpuContext& gpu, PrimitiveType type, const std::vector<std::vector<float>>& sets) {
    Scene scene;
    for (const std::vector<float>& params : sets) {
        scene.objects.push_back({.type = type, .bound = BoundKind::Box, .params = params});
    }
    return computeObjectBounds(scene, BoundEstimator::Numerical, gpu);
}

template <class Base>
class BoundFixture : public Base {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u) << "validation messages were printed above"; }
    GpuContext gpu{GpuContextOptions{}};
    DistanceProbe probe{gpu};
};

class AnalyticBoundTest : public BoundFixture<testing::TestWithParam<PrimitiveType>> {};
class NumericalBoundTest : public BoundFixture<testing::TestWithParam<PrimitiveType>> {};
class ExactSdfBoundTest : public BoundFixture<testing::TestWithParam<PrimitiveType>> {};
class BoundEstimatorTest : public BoundFixture<testing::Test> {};

TEST_P(AnalyticBoundTest, HoldsEverySurfacePoint) {
    const PrimitiveType type = GetParam();
    std::uint32_t salt = 0;
    for (const std::vector<float>& params : paramSets(type, 24, 1)) {
        ASSERT_TRUE(withinSpecs(type, params)) << describe(type, params);
        expectBoundHoldsSurface(probe, type, params, analyticBound(type, params), ++salt);
    }
}

TEST_P(NumericalBoundTest, HoldsEverySurfacePoint) {
    const PrimitiveType type = GetParam();
    const std::vector<std::vector<float>> sets = paramSets(type, 3, 2);
    const std::vector<ObjectBound> bounds = numericalBounds(gpu, type, sets);
    ASSERT_EQ(bounds.size(), sets.size());
    for (std::size_t i = 0; i < sets.size(); ++i) {
        ASSERT_TRUE(withinSpecs(type, sets[i])) << describe(type, sets[i]);
        expectBoundHoldsSurface(probe, type, sets[i], bounds[i], static_cast<std::uint32_t>(100 + i));
    }
}

// Inside the shape as well as outside: a bound that contains the shape is nowhere farther than it.
TEST_P(ExactSdfBoundTest, BoundDistanceNeverExceedsSdf) {
    const PrimitiveType type = GetParam();
    constexpr std::size_t kAnalyticSets = 8, kPointsPerSet = 12500, kNumericalPoints = 100000;
    DistanceCheck analyticCheck, numericalCheck;
    std::uint32_t salt = 0;
    for (const std::vector<float>& params : paramSets(type, kAnalyticSets, 3)) {
        checkBoundDistances(probe, type, params, analyticBound(type, params), kPointsPerSet, ++salt, analyticCheck);
    }
    const std::vector<std::vector<float>> numericalSet = paramSets(type, 1, 4);
    checkBoundDistances(probe, type, numericalSet[0], numericalBounds(gpu, type, numericalSet).at(0), kNumericalPoints, 99,
                        numericalCheck);
    for (const DistanceCheck* check : {&analyticCheck, &numericalCheck}) {
        const char* which = check == &analyticCheck ? "analytic" : "numerical";
        EXPECT_GE(check->points, 100000u);
        EXPECT_GT(check->inside, check->points / 100) << which << ": too few points inside the shape";
        EXPECT_EQ(check->sphereViolations, 0u) << which << " sphere: " << check->sphereExample;
        EXPECT_EQ(check->boxViolations, 0u) << which << " box: " << check->boxExample;
    }
}

// The numerical estimator must contain the exact extent, and be not much looser than it: each
// face and the radius by at most 0.01 + 1% of the extent (the box's side on that axis; the
// radius). Measured on these shapes: faces 0.0002 to 0.014 out, radii 0.002 to 0.026 out (a link
// of size 3), nowhere more than about half the margin.
TEST_P(AnalyticBoundTest, NumericalContainsItAndIsNotMuchLooser) {
    const PrimitiveType type = GetParam();
    const std::vector<std::vector<float>> sets = paramSets(type, 4, 5);
    const std::vector<ObjectBound> bounds = numericalBounds(gpu, type, sets);
    for (std::size_t i = 0; i < sets.size(); ++i) {
        const std::string shape = describe(type, sets[i]);
        const ObjectBound& numerical = bounds[i];
        const Aabb exact = primitiveObjectAabb(type, sets[i]);
        const glm::vec3 side = exact.max - exact.min;
        for (int axis = 0; axis < 3; ++axis) {
            const float margin = 0.01f + 0.01f * side[axis];
            const float outMin = exact.min[axis] - numerical.boxMin[axis];   // how far the numerical face lies outside
            const float outMax = numerical.boxMax[axis] - exact.max[axis];
            EXPECT_GE(outMin, -1e-5f) << shape << " axis " << axis << " min face inside the shape's extent";
            EXPECT_GE(outMax, -1e-5f) << shape << " axis " << axis << " max face inside the shape's extent";
            EXPECT_LE(outMin, margin) << shape << " axis " << axis << " min face too loose";
            EXPECT_LE(outMax, margin) << shape << " axis " << axis << " max face too loose";
        }
        const float exactRadius = primitiveBoundingRadius(type, sets[i]);
        EXPECT_EQ(numerical.sphereCentre, glm::vec3(0.0f)) << shape;
        EXPECT_GE(numerical.sphereRadius, exactRadius - 1e-5f) << shape;
        EXPECT_LE(numerical.sphereRadius - exactRadius, 0.01f + 0.01f * exactRadius) << shape << " sphere too loose";
    }
}

INSTANTIATE_TEST_SUITE_P(EveryAnalyticType, AnalyticBoundTest, testing::ValuesIn(typesWhere(analytic)), typeName);
INSTANTIATE_TEST_SUITE_P(EveryType, NumericalBoundTest, testing::ValuesIn(typesWhere(everyType)), typeName);
// Every SDF but the Mandelbulb's distance estimate and the bevel box comes from IQ's list of exact ones.
INSTANTIATE_TEST_SUITE_P(EveryExactType, ExactSdfBoundTest, testing::ValuesIn(typesWhere(exact)), typeName);

TEST_F(BoundEstimatorTest, OnlyTheMandelbulbLacksAnAnalyticBound) {
    for (const PrimitiveInfo& info : allPrimitives()) {
        EXPECT_EQ(hasAnalyticBound(info.type), info.type != PrimitiveType::Mandelbulb) << info.name;
    }
    EXPECT_THROW(analyticBound(PrimitiveType::Mandelbulb, {}), std::invalid_argument);
}

std::array<std::uint32_t, 10> bitsOf(const ObjectBound& b) {
    return {std::bit_cast<std::uint32_t>(b.sphereCentre.x), std::bit_cast<std::uint32_t>(b.sphereCentre.y),
            std::bit_cast<std::uint32_t>(b.sphereCentre.z), std::bit_cast<std::uint32_t>(b.sphereRadius),
            std::bit_cast<std::uint32_t>(b.boxMin.x),       std::bit_cast<std::uint32_t>(b.boxMin.y),
            std::bit_cast<std::uint32_t>(b.boxMin.z),       std::bit_cast<std::uint32_t>(b.boxMax.x),
            std::bit_cast<std::uint32_t>(b.boxMax.y),       std::bit_cast<std::uint32_t>(b.boxMax.z)};
}

TEST_F(BoundEstimatorTest, EstimateIsBitIdenticalOnEveryRun) {
    const std::vector<std::pair<PrimitiveType, std::vector<float>>> shapes{
        {PrimitiveType::Mandelbulb, {}}, {PrimitiveType::BoxFrame, {1.0f, 0.7f, 1.3f, 0.1f}}, {PrimitiveType::HexPrism, {1.0f, 0.5f}}};
    for (const auto& [type, params] : shapes) {
        NumericalBoundStats first, second;
        const ObjectBound a = estimateBound(probe, type, params, {}, &first);
        const ObjectBound b = estimateBound(probe, type, params, {}, &second);
        EXPECT_EQ(bitsOf(a), bitsOf(b)) << describe(type, params) << ": " << describe(a) << " then " << describe(b);
        EXPECT_EQ(first.evaluations, second.evaluations) << describe(type, params);
        EXPECT_GT(a.sphereRadius, 0.0f) << describe(type, params);
    }
}

TEST_F(BoundEstimatorTest, ObjectsSharingAShapeShareItsBound) {
    Scene scene;
    const std::vector<float> frame{1.0f, 0.7f, 1.3f, 0.1f};
    for (int i = 0; i < 3; ++i) {
        // Placement differs; the object-space bound must not.
        scene.objects.push_back({.type = PrimitiveType::Mandelbulb, .bound = BoundKind::Sphere, .params = {},
                                 .position = glm::vec3(float(i), 0.0f, 0.0f), .scale = 1.0f + float(i)});
        scene.objects.push_back({.type = PrimitiveType::BoxFrame, .bound = BoundKind::Box, .params = frame,
                                 .rotationDegrees = glm::vec3(30.0f * float(i), 0.0f, 0.0f)});
    }
    for (const BoundEstimator estimator : {BoundEstimator::Auto, BoundEstimator::Numerical}) {
        const std::vector<ObjectBound> bounds = computeObjectBounds(scene, estimator, gpu);
        const std::vector<ObjectBound> again = computeObjectBounds(scene, estimator, gpu);
        ASSERT_EQ(bounds.size(), scene.objects.size());
        for (std::size_t i = 0; i < bounds.size(); ++i) {
            EXPECT_EQ(bitsOf(bounds[i]), bitsOf(bounds[i % 2])) << "object " << i << ": " << describe(bounds[i]);
            EXPECT_EQ(bitsOf(bounds[i]), bitsOf(again[i])) << "object " << i << " on the second run";
        }
        EXPECT_NE(bitsOf(bounds[0]), bitsOf(bounds[1])) << "different shapes, different bounds";
    }
}

// The paper mirrors its box about the origin, so its pyramid (h = 4) gets y in [-4, 4]; the
// pyramid spans y in [0, 4], and the sphere around that box's centre is smaller than any sphere
// around the origin (which must reach the apex, 4 away).
TEST_F(BoundEstimatorTest, PaperPyramidBoundsAreNotMirrored) {
    const std::vector<float> params{4.0f};
    const ObjectBound bound = analyticBound(PrimitiveType::Pyramid, params);
    EXPECT_EQ(bound.boxMin, glm::vec3(-0.5f, 0.0f, -0.5f));
    EXPECT_EQ(bound.boxMax, glm::vec3(0.5f, 4.0f, 0.5f));
    EXPECT_NEAR(bound.sphereCentre.x, 0.0f, 1e-6f);
    EXPECT_NEAR(bound.sphereCentre.y, 2.0f, 1e-6f);
    EXPECT_NEAR(bound.sphereCentre.z, 0.0f, 1e-6f);
    EXPECT_LT(bound.sphereRadius, 4.0f);
    EXPECT_NEAR(bound.sphereRadius, std::sqrt(0.25f + 4.0f + 0.25f), 1e-5f);   // half the box's diagonal
    expectBoundHoldsSurface(probe, PrimitiveType::Pyramid, params, bound, 7);

    // The numerical box is not mirrored either: its floor stays at y = 0.
    const ObjectBound numerical = numericalBounds(gpu, PrimitiveType::Pyramid, {params}).at(0);
    EXPECT_GT(numerical.boxMin.y, -0.01f) << describe(numerical);
    EXPECT_LT(numerical.boxMin.y, 0.0f) << describe(numerical);
    EXPECT_GT(numerical.boxMax.y, 4.0f) << describe(numerical);
}

} // namespace
} // namespace hart
