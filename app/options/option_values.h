// Every option a user picks by name: the bounds, the BVH, its traversal and build, the bound
// estimator, the trace path and the shading, each an enum with its table of names and help.
// Values that reach a shader are the gpu_types.h constants, so the enum is the specialization
// constant. Adding a value: a row here, the code that acts on it, and its tests.
#pragma once

#include <array>
#include <cstdint>

#include "options/option_table.h"
#include "shaders/gpu_types.h"

namespace hart {

// An object's early-out bound (scene-file field "bound", --bounds).
enum class BoundKind : std::uint32_t { None = gpu::kBoundNone, Sphere = gpu::kBoundSphere, Box = gpu::kBoundBox };

template <>
struct OptionTable<BoundKind> {
    static constexpr std::array<OptionValue<BoundKind>, 3> values{{
        {BoundKind::None, "none", "no early out"},
        {BoundKind::Sphere, "sphere", "a bounding sphere"},
        {BoundKind::Box, "box", "an object-space bounding box"},
    }};
};

// How object bounds are found (--bound-estimator).
enum class BoundEstimator {
    Auto,      // analytic where the primitive has one, numerical otherwise (the Mandelbulb)
    Analytic,  // analytic only; a primitive without one is an error
    Numerical, // the sampling estimator for every primitive (the paper's method, made conservative)
};

template <>
struct OptionTable<BoundEstimator> {
    static constexpr std::array<OptionValue<BoundEstimator>, 3> values{{
        {BoundEstimator::Auto, "auto", "analytic where known, else numerical"},
        {BoundEstimator::Analytic, "analytic", "exact extents; refused for a primitive without one"},
        {BoundEstimator::Numerical, "numerical", "the paper's sampling, made conservative"},
    }};
};

// The scene BVH's node bounds (--bvh); None is brute force. Also what a built BVH holds and what
// the shaders' kBvhKind specialization constant says.
enum class BvhKind : std::uint32_t { None = gpu::kBvhNone, Sphere = gpu::kBvhSphere, Box = gpu::kBvhBox };

template <>
struct OptionTable<BvhKind> {
    static constexpr std::array<OptionValue<BvhKind>, 3> values{{
        {BvhKind::None, "none", "brute force"},
        {BvhKind::Sphere, "sphere", "bounding-sphere nodes"},
        {BvhKind::Box, "box", "bounding-box nodes"},
    }};
};

enum class BvhBuildMethod {
    Paper,     // the paper's section 6.3.2: mean-of-origins centres, every split index of every axis, O(N^2) per node
    BinnedSah, // centroid-binned SAH with a traversal cost: O(N log N)
};

template <>
struct OptionTable<BvhBuildMethod> {
    static constexpr std::array<OptionValue<BvhBuildMethod>, 2> values{{
        {BvhBuildMethod::BinnedSah, "binned", "binned SAH"},
        {BvhBuildMethod::Paper, "paper", "the paper's builder"},
    }};
};

// How the march queries the scene (--bvh-traversal); the shaders' kTraversal.
enum class Traversal : std::uint32_t {
    Linear = gpu::kTraversalLinear,   // every object at every step
    Paper = gpu::kTraversalPaper,     // the paper's BVH query
    Pruned = gpu::kTraversalPruned,   // the paper's query, nearest first, branch and bound
    Nearest = gpu::kTraversalNearest, // branch and bound down to the leaves' bounds
    Ray = gpu::kTraversalRay,         // ray-versus-bound culling, through the BVH when there is one
};

template <>
struct OptionTable<Traversal> {
    // Linear is what every query becomes without a BVH: reported as "none", never asked for.
    static constexpr std::array<OptionValue<Traversal>, 5> values{{
        {Traversal::Linear, "none", "every object at every step", false},
        {Traversal::Paper, "paper", "the paper's query"},
        {Traversal::Pruned, "pruned", "the paper's query, nearest first, branch and bound"},
        {Traversal::Nearest, "nearest", "branch and bound down to the leaves' bounds"},
        {Traversal::Ray, "ray", "ray-versus-bound culling: each ray marches only through the bounds it crosses; also without --bvh"},
    }};
};

// Which pipeline traces: the full-screen fragment shader, the compute shader (8x8 tiles into a
// storage image), or the compute shader after a list pass that lists, per 4x4 patch of pixels, the
// objects its frustum touches (Tiled: with ray culling; other traversals run it as Compute). The
// same pixel code every way.
enum class TracePath : std::uint32_t { Fragment, Compute, Tiled };

template <>
struct OptionTable<TracePath> {
    static constexpr std::array<OptionValue<TracePath>, 3> values{{
        {TracePath::Fragment, "fragment", "a full-screen triangle"},
        {TracePath::Compute, "compute", "8x8 tiles into a storage image"},
        {TracePath::Tiled, "tiled", "compute after a pass listing the objects each 4x4 patch's frustum touches; needs --bvh-traversal ray"},
    }};
};

// How a CSG group's tree is evaluated (--csg-pruning): the whole tree at every point, or the
// program its pruning grid gives the point's cell (accel/csg_pruning.h), which equals it there.
enum class CsgPruning : std::uint32_t { None, Grid };

template <>
struct OptionTable<CsgPruning> {
    static constexpr std::array<OptionValue<CsgPruning>, 2> values{{
        {CsgPruning::None, "none", "every group's whole tree at every point"},
        {CsgPruning::Grid, "grid", "per cell of a grid over each group, only the primitives that can decide its distance there"},
    }};
};

// Cells of a CSG group's pruning grid, about, before splitting (--csg-cells; accel/csg_pruning.h):
// the default, measured on LipschitzPruning's scenes (docs/results.md, "Finer pruning cells"),
// and the most the flag takes (128^3: the grid's build grows with its cells, about a second for
// the default's on 2 cores).
inline constexpr std::uint32_t kCsgGridCellsDefault = 32'768;
inline constexpr std::uint32_t kCsgGridCellsMax = 2'097'152;
// The fewest the default comes down to where the device cannot bind a scene's grids.
inline constexpr std::uint32_t kCsgGridCellsFewest = 512;

// The trace shader's colour (--shading); the shaders' kShading.
enum class Shading : std::uint32_t { Paper = gpu::kShadingPaper, Lit = gpu::kShadingLit, Steps = gpu::kShadingSteps };

template <>
struct OptionTable<Shading> {
    static constexpr std::array<OptionValue<Shading>, 3> values{{
        {Shading::Paper, "paper", "the paper's flat colour and step tint"},
        {Shading::Lit, "lit", "Lambert and ambient"},
        {Shading::Steps, "steps", "a heatmap of march steps"},
    }};
};

} // namespace hart
