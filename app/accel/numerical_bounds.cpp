#include "accel/numerical_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace hart {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A level's steps stop once they gain less than this fraction of its covering radius: the next,
// finer level gains more per evaluation.
constexpr double kLevelStopFraction = 0.25;
// float rounding in the probe's distances and in the points themselves.
constexpr double kRoundingMargin = 1e-5;

struct ProbeResult {
    double minDistance;  // NaN counted as 0
    bool anyInside;      // some sample had a negative distance
};

ProbeResult probeMin(DistanceProbe& probe, PrimitiveType type, std::span<const float> params,
                     const std::vector<glm::vec3>& points, NumericalBoundStats& stats) {
    const std::vector<float> d = probe.primitiveDistances(type, params, points);
    ProbeResult r{std::numeric_limits<double>::infinity(), false};
    for (float v : d) {
        double value = v;
        if (!std::isfinite(v)) {
            ++stats.nonFiniteSamples;
            value = 0.0;
        }
        r.minDistance = std::min(r.minDistance, value);
        r.anyInside = r.anyInside || value < 0.0;
    }
    stats.evaluations += d.size();
    return r;
}

void checkIterations(std::uint32_t& iterations, const NumericalBoundOptions& options, PrimitiveType type, const char* what) {
    if (++iterations > options.maxIterations) {
        throw std::runtime_error(std::string("numerical ") + what + " bound for " + std::string(primitiveInfo(type).name) +
                                 " did not converge in " + std::to_string(options.maxIterations) + " iterations");
    }
}

// Rows at the centres of `latitudes` bands over 180 degrees (never on the poles, where some SDFs
// divide by zero); each row has enough columns that neighbours are at most one band apart. Any
// point of the sphere is then within radius * band of a sample (along its meridian to the
// nearest row, at most half a band, then along the row, at most half a band).
std::vector<glm::vec3> sphereSamples(double radius, std::uint32_t latitudes) {
    std::vector<glm::vec3> points;
    const double band = kPi / latitudes;
    for (std::uint32_t i = 0; i < latitudes; ++i) {
        const double theta = (i + 0.5) * band;
        const double ring = std::sin(theta);
        const auto columns = static_cast<std::uint32_t>(std::max(1.0, std::ceil(2.0 * kPi * ring / band)));
        for (std::uint32_t j = 0; j < columns; ++j) {
            const double phi = 2.0 * kPi * j / columns;
            points.emplace_back(static_cast<float>(radius * ring * std::cos(phi)), static_cast<float>(radius * std::cos(theta)),
                                static_cast<float>(radius * ring * std::sin(phi)));
        }
    }
    return points;
}

double estimateSphereRadius(DistanceProbe& probe, PrimitiveType type, std::span<const float> params,
                            const NumericalBoundOptions& options, NumericalBoundStats& stats) {
    double radius = options.initialRadius;
    std::uint32_t latitudes = options.coarseLatitudes;
    std::uint32_t iterations = 0;
    for (;;) {
        checkIterations(iterations, options, type, "sphere");
        const double covering = radius * kPi / latitudes;
        const ProbeResult r = probeMin(probe, type, params, sphereSamples(radius, latitudes), stats);
        if (r.anyInside) { // the shape reaches past this sphere: nothing was proven here, start wider
            radius *= 2.0;
            latitudes = options.coarseLatitudes;
            continue;
        }
        // The balls of radius d_min around the samples cover the shell down to radius - clear.
        // Never step more than half the radius: far from the shape a distance estimate (the
        // Mandelbulb's) can exceed the radius itself.
        const double clear = std::min(r.minDistance - covering, 0.5 * radius);
        if (clear > kLevelStopFraction * covering) {
            radius -= clear;
        } else if (latitudes < options.fineLatitudes) {
            if (clear > 0.0) radius -= clear;
            latitudes = std::min(latitudes * 2, options.fineLatitudes);
        } else {
            if (clear > 0.0) radius -= clear;
            break;
        }
    }
    stats.iterations += iterations;
    return radius * (1.0 + kRoundingMargin) + kRoundingMargin;
}

struct Wall {
    int axis;      // 0, 1, 2
    int side;      // +1: the max wall, -1: the min wall
    std::uint32_t pointsPerSide;
    bool done = false;
};

// A grid of n x n points spanning the box's face on `wall`'s plane (edges included). Every point
// of the face is within half a cell diagonal of a sample.
std::vector<glm::vec3> wallSamples(const Wall& wall, const glm::dvec3& lo, const glm::dvec3& hi, double& covering) {
    const int u = (wall.axis + 1) % 3, v = (wall.axis + 2) % 3;
    const std::uint32_t n = wall.pointsPerSide;
    const double su = (hi[u] - lo[u]) / (n - 1), sv = (hi[v] - lo[v]) / (n - 1);
    covering = 0.5 * std::sqrt(su * su + sv * sv);
    const double plane = wall.side > 0 ? hi[wall.axis] : lo[wall.axis];
    std::vector<glm::vec3> points;
    points.reserve(std::size_t{n} * n);
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = 0; j < n; ++j) {
            glm::dvec3 p;
            p[wall.axis] = plane;
            p[u] = lo[u] + su * i;
            p[v] = lo[v] + sv * j;
            points.emplace_back(p);
        }
    }
    return points;
}

void estimateBox(DistanceProbe& probe, PrimitiveType type, std::span<const float> params, const NumericalBoundOptions& options,
                 NumericalBoundStats& stats, glm::vec3& boxMin, glm::vec3& boxMax) {
    glm::dvec3 lo(-options.initialRadius), hi(options.initialRadius);
    std::array<Wall, 6> walls{};
    for (int i = 0; i < 6; ++i) walls[static_cast<std::size_t>(i)] = {i / 2, (i % 2) ? 1 : -1, options.coarseWallSide};
    std::uint32_t iterations = 0;
    // Walls move in turn, each over the face of the current box: what lies beyond the other faces
    // is already proven empty, so the proven regions stay contiguous.
    while (std::any_of(walls.begin(), walls.end(), [](const Wall& w) { return !w.done; })) {
        checkIterations(iterations, options, type, "box");
        for (Wall& wall : walls) {
            if (wall.done) continue;
            double covering = 0.0;
            const ProbeResult r = probeMin(probe, type, params, wallSamples(wall, lo, hi, covering), stats);
            double& plane = wall.side > 0 ? hi[wall.axis] : lo[wall.axis];
            const double extent = hi[wall.axis] - lo[wall.axis];
            if (r.anyInside) { // the shape pokes through this wall: move it out and start over
                plane += wall.side * std::max(extent, 1.0);
                wall.pointsPerSide = options.coarseWallSide;
                continue;
            }
            const double clear = std::min(r.minDistance - covering, 0.5 * extent);
            if (clear > kLevelStopFraction * covering) {
                plane -= wall.side * clear;
            } else if (wall.pointsPerSide < options.fineWallSide) {
                if (clear > 0.0) plane -= wall.side * clear;
                wall.pointsPerSide = std::min(wall.pointsPerSide * 2, options.fineWallSide);
            } else {
                if (clear > 0.0) plane -= wall.side * clear;
                wall.done = true;
            }
        }
    }
    stats.iterations += iterations;
    const glm::dvec3 margin = kRoundingMargin * (glm::abs(lo) + glm::abs(hi)) + kRoundingMargin;
    boxMin = glm::vec3(lo - margin);
    boxMax = glm::vec3(hi + margin);
}

} // namespace

ObjectBound estimateBound(DistanceProbe& probe, PrimitiveType type, std::span<const float> params,
                          const NumericalBoundOptions& options, NumericalBoundStats* statsOut) {
    NumericalBoundStats stats;
    ObjectBound bound;
    bound.sphereCentre = glm::vec3(0.0f);
    bound.sphereRadius = static_cast<float>(estimateSphereRadius(probe, type, params, options, stats));
    estimateBox(probe, type, params, options, stats, bound.boxMin, bound.boxMax);
    if (statsOut) *statsOut = stats;
    return bound;
}

} // namespace hart
