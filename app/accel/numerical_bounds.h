// The paper's sampling bound estimators (section 6.2.2 sphere, 6.2.3 box), fixed: deterministic,
// bounded, robust to NaN and to starting inside the shape, and conservative. For a 1-Lipschitz
// SDF a sample at distance d proves the ball of radius d around it empty; a step inward is taken
// only as far as those balls cover between samples (d_min minus the grid's covering radius), so
// everything the sphere or walls sweep past is proven empty and the result contains the surface.
#pragma once

#include <cstdint>
#include <span>

#include "accel/distance_probe.h"
#include "accel/object_bounds.h"

namespace hart {

struct NumericalBoundOptions {
    float initialRadius = 10.0f;           // the paper's "maximum scene boundary"; grown if too small
    std::uint32_t coarseLatitudes = 90;    // sphere grid rows over 180 degrees (longitudes: twice)
    std::uint32_t fineLatitudes = 720;     // refined up to this before stopping
    std::uint32_t coarseWallSide = 32;     // wall grid points per side
    std::uint32_t fineWallSide = 512;
    std::uint32_t maxIterations = 4000;    // per sphere, and per wall
};

struct NumericalBoundStats {
    std::uint32_t iterations = 0;
    std::uint64_t evaluations = 0;
    std::uint64_t nonFiniteSamples = 0;    // counted as distance 0: they prove nothing
};

// Origin-centred sphere (the paper's) and asymmetric box, both in object space.
ObjectBound estimateBound(DistanceProbe& probe, PrimitiveType type, std::span<const float> params,
                          const NumericalBoundOptions& options = {}, NumericalBoundStats* stats = nullptr);

} // namespace hart
