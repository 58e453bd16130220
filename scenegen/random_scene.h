// Random scenes of up to kMaxSceneObjects objects, for benchmarking acceleration structures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "scene/scene.h"

namespace hart {

struct RandomSceneOptions {
    enum class Layout {
        Grid,       // one object per point of a cubic lattice
        Uniform,    // positions uniform in a cube
        Clustered,  // dense balls of objects scattered through a larger, mostly empty cube
        Wall,       // a square slab a few objects deep facing the main camera, which it fills: the
                    // same part of the screen (about a quarter hit) whatever the count
    };
    std::size_t count = 1000;      // 1 .. kMaxSceneObjects
    std::uint64_t seed = 1;
    Layout layout = Layout::Uniform;
    bool nonOverlapping = false;   // no two objects' world AABBs (worldAabb) intersect
};

std::string_view layoutName(RandomSceneOptions::Layout layout);
std::optional<RandomSceneOptions::Layout> findLayout(std::string_view name);

// Mixed primitive types (Mandelbulbs rarer: they are expensive), random parameters, rotations,
// uniform scales and colors; the region grows with count so density stays constant. Cameras
// "main" and "top" each hold every object in view. The same options give the same scene on every
// platform: mt19937_64, integer arithmetic, + - * / and sqrt decide the values. The one libm call,
// tan in a cone's extent, only feeds comparisons and distances that are rounded up.
// Throws std::invalid_argument for a count outside 1 .. kMaxSceneObjects.
Scene randomScene(const RandomSceneOptions& options);

} // namespace hart
