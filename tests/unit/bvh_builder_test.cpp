// BVH builder invariants: both builders, both node bounds, on random and degenerate inputs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "accel/bvh_builder.h"

namespace hart {
namespace {

BvhInput sphereInput(const glm::vec3& origin, float radius) {
    return {.box = {origin - radius, origin + radius}, .sphereCentre = origin, .sphereRadius = radius, .origin = origin};
}

// Objects in [-10, 10]^3 whose sphere is off their origin and whose box is not the sphere's box;
// every fifth repeats an earlier one exactly and every seventh shares an earlier origin.
std::vector<BvhInput> randomInputs(std::size_t count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> position(-10.0f, 10.0f), unit(0.0f, 1.0f);
    std::vector<BvhInput> inputs;
    for (std::size_t i = 0; i < count; ++i) {
        if (i >= 2 && i % 5 == 0) {
            inputs.push_back(inputs[i / 2]);
            continue;
        }
        BvhInput in;
        in.origin = (i >= 2 && i % 7 == 0) ? inputs[i / 3].origin : glm::vec3(position(rng), position(rng), position(rng));
        in.sphereRadius = 0.05f + unit(rng);
        in.sphereCentre = in.origin + 0.3f * in.sphereRadius * glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f);
        const glm::vec3 half = in.sphereRadius * glm::vec3(0.2f + unit(rng), 0.2f + unit(rng), 0.2f + unit(rng));
        in.box = {in.sphereCentre - half, in.sphereCentre + half};
        inputs.push_back(in);
    }
    return inputs;
}

struct Config {
    BvhBuildMethod method;
    BvhKind bound;
    std::uint32_t maxLeafSize;
};

std::string name(const Config& c) {
    return std::string(c.method == BvhBuildMethod::Paper ? "paper" : "binned") + (c.bound == BvhKind::Sphere ? " sphere" : " box") +
           " K=" + std::to_string(c.maxLeafSize);
}

BvhBuildOptions options(const Config& c) { return {.method = c.method, .nodeBound = c.bound, .maxLeafSize = c.maxLeafSize}; }

const std::vector<Config> kConfigs = {
    {BvhBuildMethod::Paper, BvhKind::Sphere, 1}, {BvhBuildMethod::Paper, BvhKind::Box, 1},
    {BvhBuildMethod::Paper, BvhKind::Box, 3},    {BvhBuildMethod::BinnedSah, BvhKind::Sphere, 1},
    {BvhBuildMethod::BinnedSah, BvhKind::Box, 1}, {BvhBuildMethod::BinnedSah, BvhKind::Sphere, 4},
    {BvhBuildMethod::BinnedSah, BvhKind::Box, 4},
};

bool isLeaf(const gpu::GpuBvhNode& node) { return node.link.y != 0; }

// Does the node's bound hold this sphere (sphere nodes) or box (box nodes), within slack?
bool holds(const gpu::GpuBvhNode& node, BvhKind kind, const glm::vec3& centre, float radius, float slack) {
    if (kind == BvhKind::Sphere) return glm::length(centre - glm::vec3(node.boundA)) + radius <= node.boundA.w + slack;
    return glm::all(glm::greaterThanEqual(centre - radius, glm::vec3(node.boundA) - slack)) &&
           glm::all(glm::lessThanEqual(centre + radius, glm::vec3(node.boundB) + slack));
}
bool holdsBox(const gpu::GpuBvhNode& node, const glm::vec3& min, const glm::vec3& max, float slack) {
    return glm::all(glm::greaterThanEqual(min, glm::vec3(node.boundA) - slack)) &&
           glm::all(glm::lessThanEqual(max, glm::vec3(node.boundB) + slack));
}
bool holdsNode(const gpu::GpuBvhNode& node, BvhKind kind, const gpu::GpuBvhNode& child, float slack) {
    if (kind == BvhKind::Sphere) return holds(node, kind, glm::vec3(child.boundA), child.boundA.w, slack);
    return holdsBox(node, glm::vec3(child.boundA), glm::vec3(child.boundB), slack);
}

// Checks every structural and containment invariant of the issue; failures name the node.
void expectValid(const FlatBvh& bvh, const std::vector<BvhInput>& inputs, const Config& config) {
    SCOPED_TRACE(name(config) + ", " + std::to_string(inputs.size()) + " objects");
    const auto n = static_cast<std::uint32_t>(inputs.size());
    const auto nodeCount = static_cast<std::uint32_t>(bvh.nodes.size());
    ASSERT_GE(nodeCount, 1u);
    ASSERT_LE(nodeCount, 2 * n - 1);

    // objectOrder is a permutation of the inputs.
    ASSERT_EQ(bvh.objectOrder.size(), inputs.size());
    std::vector<std::uint32_t> sorted = bvh.objectOrder;
    std::sort(sorted.begin(), sorted.end());
    for (std::uint32_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i) << "objectOrder is not a permutation";

    // Depth-first links, and each node's object range [first, end) derived from its leaves.
    std::vector<std::uint32_t> first(nodeCount), end(nodeCount), depth(nodeCount, 0);
    EXPECT_EQ(bvh.nodes[0].link.z, nodeCount) << "root skip";
    depth[0] = 1;
    std::uint32_t leaves = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
    for (std::uint32_t i = 0; i < nodeCount; ++i) {
        const glm::uvec4 link = bvh.nodes[i].link;
        EXPECT_EQ(link.w, 0u) << "node " << i;
        if (isLeaf(bvh.nodes[i])) {
            ++leaves;
            EXPECT_LE(link.y, config.maxLeafSize) << "leaf " << i;
            ASSERT_LE(link.x + link.y, n) << "leaf " << i;
            EXPECT_EQ(link.z, i + 1) << "leaf " << i << " skip";
            ranges.emplace_back(link.x, link.y);
        } else {
            ASSERT_GT(link.x, i + 1) << "node " << i << " right child";
            ASSERT_LT(link.x, nodeCount) << "node " << i << " right child";
            EXPECT_EQ(bvh.nodes[i + 1].link.z, link.x) << "node " << i << ": left subtree must end where the right child starts";
            EXPECT_EQ(link.z, bvh.nodes[link.x].link.z) << "node " << i << " skip";
            depth[i + 1] = depth[link.x] = depth[i] + 1;
        }
    }
    for (std::uint32_t i = nodeCount; i-- > 0;) {
        const glm::uvec4 link = bvh.nodes[i].link;
        if (isLeaf(bvh.nodes[i])) {
            first[i] = link.x;
            end[i] = link.x + link.y;
        } else {
            EXPECT_EQ(end[i + 1], first[link.x]) << "node " << i << ": children's objects are not adjacent";
            first[i] = first[i + 1];
            end[i] = end[link.x];
        }
    }
    EXPECT_EQ(first[0], 0u);
    EXPECT_EQ(end[0], n);
    EXPECT_EQ(bvh.leafCount, leaves);
    EXPECT_EQ(bvh.depth, *std::max_element(depth.begin(), depth.end()));
    EXPECT_LE(bvh.depth, options(config).maxDepth);
    EXPECT_EQ(bvh.nodeBound, config.bound);

    // Leaf ranges partition [0, n).
    std::sort(ranges.begin(), ranges.end());
    std::uint32_t next = 0;
    for (const auto& [start, count] : ranges) {
        EXPECT_EQ(start, next) << "leaf ranges leave a gap or overlap";
        next = start + count;
    }
    EXPECT_EQ(next, n);

    // Containment. Binned nodes hold their children's bounds; the paper's mean-centred nodes hold every
    // object below them but not always their children's bounds (a child centred elsewhere can poke out).
    float scale = 1.0f;
    for (const BvhInput& in : inputs) scale = std::max(scale, glm::length(in.sphereCentre) + in.sphereRadius);
    const float slack = 1e-5f * scale;
    const bool paper = config.method == BvhBuildMethod::Paper;
    for (std::uint32_t i = 0; i < nodeCount; ++i) {
        const gpu::GpuBvhNode& node = bvh.nodes[i];
        if (!paper && !isLeaf(node)) {
            EXPECT_TRUE(holdsNode(node, config.bound, bvh.nodes[i + 1], slack)) << "node " << i << " left child";
            EXPECT_TRUE(holdsNode(node, config.bound, bvh.nodes[node.link.x], slack)) << "node " << i << " right child";
        }
        if (!paper && !isLeaf(node) && i != 0) continue; // the objects follow from the children (checked at the root too)
        for (std::uint32_t k = first[i]; k < end[i]; ++k) {
            const BvhInput& in = inputs[bvh.objectOrder[k]];
            if (paper) {
                const float originRadius = glm::length(in.sphereCentre - in.origin) + in.sphereRadius;
                EXPECT_TRUE(holds(node, config.bound, in.origin, originRadius, slack)) << "node " << i << " object " << bvh.objectOrder[k];
            } else if (config.bound == BvhKind::Sphere) {
                EXPECT_TRUE(holds(node, config.bound, in.sphereCentre, in.sphereRadius, slack)) << "node " << i << " object " << bvh.objectOrder[k];
            } else {
                EXPECT_TRUE(holdsBox(node, in.box.min, in.box.max, slack)) << "node " << i << " object " << bvh.objectOrder[k];
            }
        }
    }
}

bool sameBytes(const FlatBvh& a, const FlatBvh& b) {
    return a.nodes.size() == b.nodes.size() && a.objectOrder == b.objectOrder && a.depth == b.depth &&
           std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(gpu::GpuBvhNode)) == 0;
}

TEST(BvhBuilder, RandomInputsKeepEveryInvariant) {
    for (const Config& config : kConfigs) {
        for (std::size_t count : {1u, 2u, 3u, 17u, 1000u}) {
            const std::vector<BvhInput> inputs = randomInputs(count, static_cast<unsigned>(count));
            expectValid(buildBvh(inputs, options(config)), inputs, config);
        }
    }
}

TEST(BvhBuilder, DegenerateInputsStillSplitToLeafSize) {
    for (const Config& config : kConfigs) {
        // All objects identical: no axis separates them, yet no leaf may exceed maxLeafSize.
        const std::vector<BvhInput> same(100, sphereInput({1.0f, 2.0f, 3.0f}, 0.5f));
        const FlatBvh bvh = buildBvh(same, options(config));
        expectValid(bvh, same, config);
        // The binned builder halves what it cannot separate (100, 50, 25, 13, 7, 4, 2, 1). The paper's
        // cost ties at every index up to rounding, so it would peel objects off like a list; maxDepth stops it.
        if (config.method == BvhBuildMethod::BinnedSah) {
            EXPECT_EQ(bvh.depth, config.maxLeafSize == 1 ? 8u : 6u) << name(config);
        }
        // Points (zero-size bounds) on one line.
        std::vector<BvhInput> points;
        for (int i = 0; i < 20; ++i) points.push_back(sphereInput({static_cast<float>(i % 4), 0.0f, 0.0f}, 0.0f));
        expectValid(buildBvh(points, options(config)), points, config);
    }
}

// Objects at x = 2^i: every SAH split peels off the farthest few, so the tree would be a list.
TEST(BvhBuilder, MaxDepthHalvesWhereTheTreeWouldGrowTooDeep) {
    std::vector<BvhInput> inputs;
    for (int i = 0; i < 60; ++i) inputs.push_back(sphereInput({std::ldexp(1.0f, i), 0.0f, 0.0f}, 0.1f));
    for (const Config& config : kConfigs) {
        BvhBuildOptions unbounded = options(config);
        unbounded.maxDepth = 1000;
        EXPECT_GT(buildBvh(inputs, unbounded).depth, 10u) << name(config) << ": the input no longer tests the cap";
        BvhBuildOptions capped = options(config);
        capped.maxDepth = 1 + (config.maxLeafSize == 1 ? 6u : config.maxLeafSize == 3 ? 5u : 4u); // 60 halves to 1, 3 or 4
        const FlatBvh bvh = buildBvh(inputs, capped);
        EXPECT_LE(bvh.depth, capped.maxDepth) << name(config);
        expectValid(bvh, inputs, config);
        --capped.maxDepth;
        EXPECT_THROW(buildBvh(inputs, capped), std::invalid_argument) << name(config);
    }
}

TEST(BvhBuilder, SameInputGivesSameBytes) {
    const std::vector<BvhInput> inputs = randomInputs(1000, 7);
    for (const Config& config : kConfigs) {
        const FlatBvh a = buildBvh(inputs, options(config));
        const std::vector<BvhInput> copy = inputs;
        const FlatBvh b = buildBvh(copy, options(config));
        EXPECT_TRUE(sameBytes(a, b)) << name(config);
    }
}

// Subtrees of 2^14 objects and more are built on threads of their own: any count of threads
// gives the bytes one thread gives, for box and sphere nodes and for skewed inputs.
TEST(BvhBuilder, ThreadsBuildTheSameBytesAsOne) {
    std::vector<BvhInput> skewed = randomInputs(60'000, 11);
    for (std::size_t i = 0; i < skewed.size(); i += 3) skewed[i] = sphereInput({0.001f * static_cast<float>(i % 7), 0.0f, 0.0f}, 0.01f);
    for (const std::vector<BvhInput>& inputs : {randomInputs(100'000, 5), skewed}) {
        for (const Config& config : kConfigs) {
            if (config.method != BvhBuildMethod::BinnedSah) continue;
            BvhBuildOptions serial = options(config);
            serial.threads = 1;
            const FlatBvh one = buildBvh(inputs, serial);
            for (std::uint32_t threads : {2u, 3u, 8u}) {
                BvhBuildOptions parallel = options(config);
                parallel.threads = threads;
                const FlatBvh many = buildBvh(inputs, parallel);
                EXPECT_TRUE(sameBytes(one, many)) << name(config) << ", " << threads << " threads";
                EXPECT_EQ(one.leafCount, many.leafCount) << name(config) << ", " << threads << " threads";
            }
        }
    }
}

TEST(BvhBuilder, EmptyInputGivesEmptyTree) {
    const FlatBvh bvh = buildBvh({}, {});
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_TRUE(bvh.objectOrder.empty());
    EXPECT_EQ(bvh.depth, 0u);
}

TEST(BvhBuilder, RejectsBadOptionsAndInputs) {
    const std::vector<BvhInput> inputs = randomInputs(3, 1);
    EXPECT_THROW(buildBvh(inputs, {.maxLeafSize = 0}), std::invalid_argument);
    EXPECT_THROW(buildBvh(inputs, {.bins = 1}), std::invalid_argument);
    EXPECT_THROW(buildBvh(inputs, {.objectCost = 0.0f}), std::invalid_argument);
    std::vector<BvhInput> bad = inputs;
    bad[1].sphereRadius = std::nanf("");
    EXPECT_THROW(buildBvh(bad, {}), std::invalid_argument);
    bad = inputs;
    std::swap(bad[2].box.min.x, bad[2].box.max.x);
    EXPECT_THROW(buildBvh(bad, {}), std::invalid_argument);
}

// Origins at x = 10, 0, 1 (in that input order), radius 0.5. Splits on x, by hand (area 4 pi r^2 times count):
// {0} | {1, 10}: 0.25 + 25 * 2 = 50.25;  {0, 1} | {10}: 1 * 2 + 0.25 = 2.25, the cheapest (y and z tie
// at 2.25 in input order, and the first axis wins a tie).
TEST(BvhBuilderPaper, ThreeSpheresByHand) {
    const std::vector<BvhInput> inputs = {sphereInput({10, 0, 0}, 0.5f), sphereInput({0, 0, 0}, 0.5f), sphereInput({1, 0, 0}, 0.5f)};
    const FlatBvh bvh = buildBvh(inputs, {.method = BvhBuildMethod::Paper, .nodeBound = BvhKind::Sphere, .maxLeafSize = 1});
    ASSERT_EQ(bvh.nodes.size(), 5u);
    EXPECT_EQ(bvh.objectOrder, (std::vector<std::uint32_t>{1, 2, 0}));
    // Root: centre = mean of origins = 11/3; radius = max |o - c| + r = (10 - 11/3) + 0.5 = 41/6.
    EXPECT_NEAR(bvh.nodes[0].boundA.x, 11.0f / 3.0f, 1e-6f);
    EXPECT_FLOAT_EQ(bvh.nodes[0].boundA.y, 0.0f);
    EXPECT_NEAR(bvh.nodes[0].boundA.w, 41.0f / 6.0f, 1e-5f);
    EXPECT_GE(bvh.nodes[0].boundA.w, 41.0f / 6.0f); // rounded outwards
    EXPECT_EQ(bvh.nodes[0].link, glm::uvec4(4, 0, 5, 0));
    // {0, 1}: centre 0.5, radius 0.5 + 0.5 = 1; its leaves are the objects' own spheres.
    EXPECT_EQ(bvh.nodes[1].boundA, glm::vec4(0.5f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(bvh.nodes[1].link, glm::uvec4(3, 0, 4, 0));
    EXPECT_EQ(bvh.nodes[2].boundA, glm::vec4(0.0f, 0.0f, 0.0f, 0.5f));
    EXPECT_EQ(bvh.nodes[2].link, glm::uvec4(0, 1, 3, 0));
    EXPECT_EQ(bvh.nodes[3].boundA, glm::vec4(1.0f, 0.0f, 0.0f, 0.5f));
    EXPECT_EQ(bvh.nodes[3].link, glm::uvec4(1, 1, 4, 0));
    EXPECT_EQ(bvh.nodes[4].boundA, glm::vec4(10.0f, 0.0f, 0.0f, 0.5f));
    EXPECT_EQ(bvh.nodes[4].link, glm::uvec4(2, 1, 5, 0));
    EXPECT_EQ(bvh.depth, 3u);
    EXPECT_EQ(bvh.leafCount, 3u);
}

// The paper sizes boxes from sphere radii about the mean origin: origins (0,0,0) r 1 and (4,0,0) r 2 give
// centre (2,0,0) and half extents (max(2+1, 2+2), max(0+1, 0+2), 2) = (4, 2, 2), whatever the objects' boxes.
TEST(BvhBuilderPaper, BoxFromSphereRadiiByHand) {
    std::vector<BvhInput> inputs = {sphereInput({0, 0, 0}, 1.0f), sphereInput({4, 0, 0}, 2.0f)};
    inputs[1].box = {{3.9f, -0.1f, -0.1f}, {4.1f, 0.1f, 0.1f}}; // ignored by the paper's rule
    const FlatBvh bvh = buildBvh(inputs, {.method = BvhBuildMethod::Paper, .nodeBound = BvhKind::Box, .maxLeafSize = 1});
    ASSERT_EQ(bvh.nodes.size(), 3u);
    EXPECT_EQ(glm::vec3(bvh.nodes[0].boundA), glm::vec3(-2.0f, -2.0f, -2.0f));
    EXPECT_EQ(glm::vec3(bvh.nodes[0].boundB), glm::vec3(6.0f, 2.0f, 2.0f));
    EXPECT_EQ(glm::vec3(bvh.nodes[2].boundA), glm::vec3(2.0f, -2.0f, -2.0f)); // leaf: extent r around the origin
    EXPECT_EQ(glm::vec3(bvh.nodes[2].boundB), glm::vec3(6.0f, 2.0f, 2.0f));
}

// A sphere off its object's origin counts with radius |centre - origin| + r about the origin.
TEST(BvhBuilderPaper, OffCentreSphereMeasuredFromOrigin) {
    BvhInput in = sphereInput({1, 2, 3}, 0.5f);
    in.sphereCentre = {1, 2, 3.25f};
    const FlatBvh bvh = buildBvh(std::vector<BvhInput>{in}, {.method = BvhBuildMethod::Paper, .nodeBound = BvhKind::Sphere});
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].boundA, glm::vec4(1.0f, 2.0f, 3.0f, 0.75f));
}

// Two clusters 100 apart: the root must split at the gap, on x.
TEST(BvhBuilderBinned, SplitsTwoClustersAtTheGap) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<BvhInput> inputs;
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 p(u(rng) + (i % 2 == 0 ? 0.0f : 100.0f), 5.0f * u(rng), 5.0f * u(rng));
        inputs.push_back(sphereInput(p, 0.1f));
    }
    for (BvhKind bound : {BvhKind::Box, BvhKind::Sphere}) {
        const FlatBvh bvh = buildBvh(inputs, {.nodeBound = bound, .maxLeafSize = 4});
        const std::uint32_t right = bvh.nodes[0].link.x;
        ASSERT_FALSE(isLeaf(bvh.nodes[0]));
        std::uint32_t leftmost = right; // the right subtree's first object is its leftmost leaf's
        while (!isLeaf(bvh.nodes[leftmost])) ++leftmost;
        ASSERT_EQ(bvh.nodes[leftmost].link.x, 50u) << "objects left of the root's split";
        const bool leftIsFar = inputs[bvh.objectOrder[0]].origin.x > 50.0f;
        for (std::uint32_t k = 0; k < 100; ++k) {
            EXPECT_EQ(inputs[bvh.objectOrder[k]].origin.x > 50.0f, (k < 50) == leftIsFar) << "object at slot " << k;
        }
    }
}

// With a high traversal cost, a few close objects stay in one leaf rather than split.
TEST(BvhBuilderBinned, TraversalCostKeepsSmallClustersInOneLeaf) {
    const std::vector<BvhInput> inputs = {sphereInput({0, 0, 0}, 1.0f), sphereInput({0.5f, 0, 0}, 1.0f), sphereInput({1.0f, 0, 0}, 1.0f)};
    EXPECT_EQ(buildBvh(inputs, {.maxLeafSize = 4, .traversalCost = 10.0f}).nodes.size(), 1u);
    EXPECT_EQ(buildBvh(inputs, {.maxLeafSize = 1, .traversalCost = 10.0f}).nodes.size(), 5u); // the cap wins
    const std::vector<BvhInput> apart = {sphereInput({0, 0, 0}, 0.1f), sphereInput({50.0f, 0, 0}, 0.1f)};
    EXPECT_EQ(buildBvh(apart, {.maxLeafSize = 4}).nodes.size(), 3u);
}

// Sphere nodes hold their children and are no larger than needed for two children.
TEST(BvhBuilderBinned, SphereNodeEnclosesTwoSpheresTightly) {
    const std::vector<BvhInput> inputs = {sphereInput({-3, 0, 0}, 1.0f), sphereInput({3, 0, 0}, 2.0f)};
    const FlatBvh bvh = buildBvh(inputs, {.nodeBound = BvhKind::Sphere, .maxLeafSize = 1});
    ASSERT_EQ(bvh.nodes.size(), 3u);
    // Span from x = -4 to x = 5: centre 0.5, radius 4.5.
    EXPECT_NEAR(bvh.nodes[0].boundA.x, 0.5f, 1e-6f);
    EXPECT_NEAR(bvh.nodes[0].boundA.w, 4.5f, 1e-6f);
}

TEST(BvhInputs, TransformsBoundsToWorld) {
    Scene scene;
    SceneObject object;
    object.position = {10, 20, 30};
    object.rotationDegrees = {0, 0, 90}; // x -> y, y -> -x
    object.scale = 2.0f;
    scene.objects = {object};
    const ObjectBound bound{.sphereCentre = {1, 0, 0}, .sphereRadius = 3.0f, .boxMin = {-1, -2, -3}, .boxMax = {1, 2, 3}};
    const std::vector<BvhInput> inputs = bvhInputs(scene, std::vector<ObjectBound>{bound});
    ASSERT_EQ(inputs.size(), 1u);
    const BvhInput& in = inputs[0];
    EXPECT_EQ(in.origin, glm::vec3(10, 20, 30));
    EXPECT_NEAR(in.sphereCentre.x, 10.0f, 1e-5f);
    EXPECT_NEAR(in.sphereCentre.y, 22.0f, 1e-5f);
    EXPECT_NEAR(in.sphereCentre.z, 30.0f, 1e-5f);
    EXPECT_FLOAT_EQ(in.sphereRadius, 6.0f);
    // The rotated box is (10, 20, 30) -+ (4, 2, 6); the sphere's box, (10, 22, 30) -+ 6, holds it and clips nothing.
    EXPECT_NEAR(in.box.min.x, 6.0f, 1e-5f);
    EXPECT_NEAR(in.box.max.x, 14.0f, 1e-5f);
    EXPECT_NEAR(in.box.min.y, 18.0f, 1e-5f);
    EXPECT_NEAR(in.box.max.y, 22.0f, 1e-5f);
    EXPECT_NEAR(in.box.min.z, 24.0f, 1e-5f);
    EXPECT_NEAR(in.box.max.z, 36.0f, 1e-5f);
}

TEST(BvhInputs, ClipsRotatedBoxToTheSphere) {
    Scene scene;
    SceneObject object;
    object.rotationDegrees = {0, 0, 45};
    scene.objects = {object};
    // A unit sphere's bounds: the box turned 45 degrees reaches sqrt(2) in x and y; the sphere only 1.
    const ObjectBound bound{.sphereRadius = 1.0f, .boxMin = glm::vec3(-1.0f), .boxMax = glm::vec3(1.0f)};
    const BvhInput in = bvhInputs(scene, std::vector<ObjectBound>{bound})[0];
    EXPECT_NEAR(in.box.min.x, -1.0f, 1e-6f);
    EXPECT_NEAR(in.box.max.y, 1.0f, 1e-6f);
    EXPECT_NEAR(in.box.max.z, 1.0f, 1e-6f);
}

TEST(BvhInputs, RejectsMissingBounds) {
    Scene scene;
    scene.objects.resize(2);
    const ObjectBound real{.sphereRadius = 1.0f, .boxMin = glm::vec3(-1.0f), .boxMax = glm::vec3(1.0f)};
    EXPECT_THROW(bvhInputs(scene, std::vector<ObjectBound>{real}), std::invalid_argument);
    EXPECT_THROW(bvhInputs(scene, std::vector<ObjectBound>{real, ObjectBound{}}), std::invalid_argument);
}

// The paper's builder tries every split index, O(N^2) per node: 10^4 objects take seconds, so time 10^3.
TEST(BvhBuilderPaper, BuildTime) {
    const std::vector<BvhInput> inputs = randomInputs(1000, 11);
    for (BvhKind bound : {BvhKind::Sphere, BvhKind::Box}) {
        const FlatBvh bvh = buildBvh(inputs, {.method = BvhBuildMethod::Paper, .nodeBound = bound, .maxLeafSize = 1});
        std::printf("paper %s, %zu objects: %.1f ms, %zu nodes, depth %u\n", bound == BvhKind::Sphere ? "sphere" : "box",
                    inputs.size(), bvh.buildMs, bvh.nodes.size(), bvh.depth);
        EXPECT_EQ(bvh.leafCount, inputs.size());
        EXPECT_LT(bvh.buildMs, 2'000.0);
    }
}

// Random objects at the density of the small tests, spread over a box count^(1/3) times wider.
std::vector<BvhInput> spreadInputs(std::size_t count) {
    std::vector<BvhInput> inputs = randomInputs(count, 5);
    const float spread = std::cbrt(static_cast<float>(count) / 1000.0f) - 1.0f;
    for (BvhInput& in : inputs) {
        const glm::vec3 shift = spread * in.origin;
        in.origin += shift;
        in.sphereCentre += shift;
        in.box = {in.box.min + shift, in.box.max + shift};
    }
    return inputs;
}

// The scaling requirement: 10^6 objects built in seconds, not minutes, on 2 cores. Invariants are checked on the largest tree.
TEST(BvhBuilderBinned, MillionObjectsInSeconds) {
    for (std::size_t count : {10'000u, 100'000u, 1'000'000u}) {
        const std::vector<BvhInput> inputs = spreadInputs(count);
        for (BvhKind bound : {BvhKind::Box, BvhKind::Sphere}) {
            if (bound == BvhKind::Sphere && count != 100'000u) continue; // sphere nodes cost ~20% more
            const Config config{BvhBuildMethod::BinnedSah, bound, 4};
            const FlatBvh bvh = buildBvh(inputs, options(config));
            std::printf("binned %s K=4, %zu objects: %.1f ms, %zu nodes, %u leaves, depth %u\n",
                        bound == BvhKind::Sphere ? "sphere" : "box", count, bvh.buildMs, bvh.nodes.size(), bvh.leafCount, bvh.depth);
            EXPECT_LT(bvh.buildMs, 20'000.0);
            if (count == 1'000'000u) expectValid(bvh, inputs, config);
        }
    }
}

} // namespace
} // namespace hart
