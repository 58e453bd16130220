// The scene-wide BVH (the paper's section 6.3), built on the host and flattened into gpu::GpuBvhNode.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "shaders/gpu_types.h"
#include "accel/object_bounds.h"
#include "scene/primitive_extent.h"
#include "scene/scene.h"

namespace hart {

// One object as the builder sees it, in world space.
struct BvhInput {
    Aabb box;                   // contains the object's surface
    glm::vec3 sphereCentre{0.0f};
    float sphereRadius = 0.0f;  // the sphere contains the surface too
    glm::vec3 origin{0.0f};     // the object's position: the paper's builder centres nodes on origins
};

struct BvhBuildOptions {
    BvhBuildMethod method = BvhBuildMethod::BinnedSah;
    BvhKind nodeBound = BvhKind::Box; // Sphere or Box
    std::uint32_t maxLeafSize = 4;  // no leaf holds more; the paper's is 1. Provisional until benchmarked.
    std::uint32_t bins = 32;        // per axis (BinnedSah)
    float traversalCost = 1.0f;     // SAH cost of visiting a node (BinnedSah)
    float objectCost = 1.0f;        // SAH cost of evaluating one object (BinnedSah)
    // Most levels (root = 1): a split that would leave a side unable to reach leaves by halving in the
    // levels left is made at the median instead. The GPU's stack of kBvhMaxDepth holds this deep a tree.
    std::uint32_t maxDepth = gpu::kBvhMaxDepth;
    // Threads for the BinnedSah build (0: the machine's, at most 8); any count builds the same tree.
    std::uint32_t threads = 0;
};

struct FlatBvh {
    std::vector<gpu::GpuBvhNode> nodes;    // depth-first; empty only for no inputs
    std::vector<std::uint32_t> objectOrder; // objectOrder[k] = input index of the k-th object in leaf order
    BvhKind nodeBound = BvhKind::Box;       // what boundA and boundB hold: Sphere or Box
    std::uint32_t depth = 0;                // levels: 1 for a lone root leaf, at most options.maxDepth
    std::uint32_t leafCount = 0;
    double buildMs = 0.0;                   // wall time of buildBvh
};

// The same inputs and options give the same nodes and order, bit for bit. Throws
// std::invalid_argument for non-finite inputs, maxLeafSize 0, bins < 2, bad costs, or a maxDepth
// too small for the object count (1 + log2(count / maxLeafSize) levels are needed).
FlatBvh buildBvh(std::span<const BvhInput> inputs, const BvhBuildOptions& options);

// World-space inputs from object-space bounds (one per scene object, in scene order): the box's
// corners through rotation, scale and translation, re-boxed and clipped to the world sphere's box.
// Throws std::invalid_argument when the counts differ or a bound is empty (computeObjectBounds
// fills every object's only with allObjects = true).
std::vector<BvhInput> bvhInputs(const Scene& scene, std::span<const ObjectBound> objectSpaceBounds);

} // namespace hart
