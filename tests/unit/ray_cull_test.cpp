// Ray-versus-bound culling (the ray traversal) on the device: the same hits as brute force, zero
// SDF evaluations for rays that miss every bound, and the fallbacks (a full candidate list,
// a camera inside an object, the step limit) behave as the plain march does.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "accel/bvh_builder.h"
#include "measure/cost_summary.h"
#include "gpu/gpu_context.h"
#include "scenegen/random_scene.h"
#include "render/renderer.h"
#include "render/scene_setup.h"
#include "render/tile_bands.h"

namespace hart {
namespace {

class RayCullTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u) << "validation messages were printed above"; }

    // Renders with brute force, the given traversal and BVH kind; returns the costs.
    std::vector<gpu::PixelCost> render(const Scene& scene, BvhKind bvh, Traversal traversal, std::uint32_t size,
                                       TracePath path = TracePath::Fragment) {
        AccelerationOptions options;
        options.bvh = bvh;
        options.traversal = traversal;
        const PreparedScene prepared = prepareScene(scene, options, gpu);
        Renderer renderer(gpu, prepared.scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr);
        return renderer.render(scene.cameras.front(), size, size, {.recordCost = true, .traversal = prepared.traversal, .path = path}).costs;
    }

    GpuContext gpu{GpuContextOptions{}};
};

Scene sphereScene(float radius, float distance) {
    Scene scene;
    scene.name = "sphere";
    scene.objects.push_back({.type = PrimitiveType::Sphere, .params = {radius}, .color = {1, 0, 0}});
    scene.cameras.push_back({.name = "axis", .position = {0, 0, distance}, .forward = {0, 0, -1}, .fovYDegrees = 60.0f});
    return scene;
}

constexpr std::uint32_t kSize = 96; // pixels per side

bool hit(const gpu::PixelCost& c) { return (c.flags & gpu::kCostHit) != 0u; }

// Pixels hit by one and not the other.
std::size_t hitMismatches(const std::vector<gpu::PixelCost>& a, const std::vector<gpu::PixelCost>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += hit(a[i]) != hit(b[i]);
    return n;
}

TEST_F(RayCullTest, MissRaysEvaluateNoSdf) {
    const Scene scene = sphereScene(1.0f, 4.0f);
    const auto costs = render(scene, BvhKind::None, Traversal::Ray, kSize);
    const CostSummary cost = summarizeCosts(costs, kSize);
    EXPECT_GT(cost.hitPixels, 0u);
    // A ray evaluates the sphere only when it crosses its bound grown by the hit epsilon: every
    // other miss costs nothing but the interval test.
    std::size_t evaluatingMisses = 0;
    for (const gpu::PixelCost& c : costs) {
        if (!hit(c) && c.sdfEvals > 0) ++evaluatingMisses;
    }
    EXPECT_LT(evaluatingMisses, cost.missPixels / 100) << "misses that evaluated the SDF";
    EXPECT_EQ(costs.front().sdfEvals, 0u); // the corner
    EXPECT_EQ(costs.front().steps, 0u);
    EXPECT_EQ(costs.front().boundEvals, 1u);
}

TEST_F(RayCullTest, SphereHitsMatchBruteForce) {
    const Scene scene = sphereScene(1.0f, 4.0f);
    const auto brute = render(scene, BvhKind::None, Traversal::Linear, kSize);
    const auto culled = render(scene, BvhKind::None, Traversal::Ray, kSize);
    EXPECT_LE(hitMismatches(brute, culled), 2u);
    // Rays start at the bound's entry, a hair from the surface.
    EXPECT_LT(summarizeCosts(culled, kSize).meanStepsHit, summarizeCosts(brute, kSize).meanStepsHit);
}

TEST_F(RayCullTest, RandomRotatedScaledScenesMatchBruteForce) {
    for (const auto layout : {RandomSceneOptions::Layout::Uniform, RandomSceneOptions::Layout::Clustered}) {
        Scene scene = randomScene({.count = 300, .seed = 7, .layout = layout});
        const auto brute = render(scene, BvhKind::None, Traversal::Linear, kSize);
        const std::size_t hits = summarizeCosts(brute, kSize).hitPixels;
        ASSERT_GT(hits, 100u) << layoutName(layout);
        for (const BvhKind bvh : {BvhKind::None, BvhKind::Box, BvhKind::Sphere}) {
            const auto culled = render(scene, bvh, Traversal::Ray, kSize);
            EXPECT_LE(hitMismatches(brute, culled), 8u) << layoutName(layout) << " bvh " << optionName(bvh);
        }
    }
}

// The tiled path's list pass counts each 8x8 tile's work on the tile's first pixel; every other
// pixel's counters are its ray's own.
bool isTileListBuilder(std::size_t pixel, std::uint32_t width) {
    return pixel % width % gpu::kTileListTileSize == 0u && pixel / width % gpu::kTileListTileSize == 0u;
}

// The tiled compute path: rays march the objects of their 4x4 patch's frustum list, not the BVH. Same
// hits and hit objects as each ray's own traversal, with and without a BVH, on partial edge tiles
// (the size is not a multiple of 8); the rays open no BVH node and test fewer bounds.
TEST_F(RayCullTest, TiledPathHitsWhatEachRaysOwnTraversalHits) {
    const std::uint32_t size = kSize + 5;
    for (const auto layout : {RandomSceneOptions::Layout::Uniform, RandomSceneOptions::Layout::Wall}) {
        Scene scene = randomScene({.count = 300, .seed = 7, .layout = layout});
        for (const BvhKind bvh : {BvhKind::None, layout == RandomSceneOptions::Layout::Wall ? BvhKind::Sphere : BvhKind::Box}) {
            SCOPED_TRACE(std::string(layoutName(layout)) + " bvh " + optionName(bvh));
            const auto own = render(scene, bvh, Traversal::Ray, size);
            const auto tiled = render(scene, bvh, Traversal::Ray, size, TracePath::Tiled);
            ASSERT_EQ(own.size(), tiled.size());
            std::size_t objectMismatches = 0, rayNodes = 0, ownBounds = 0, tiledBounds = 0, builders = 0, listNodes = 0, listBounds = 0;
            for (std::size_t i = 0; i < own.size(); ++i) {
                objectMismatches += own[i].objectIndex != tiled[i].objectIndex;
                if (isTileListBuilder(i, size)) {
                    ++builders;
                    listNodes += tiled[i].nodesVisited;
                    listBounds += tiled[i].boundEvals;
                    continue;
                }
                rayNodes += tiled[i].nodesVisited;
                ownBounds += own[i].boundEvals;
                tiledBounds += tiled[i].boundEvals;
            }
            EXPECT_GT(summarizeCosts(own, size).hitPixels, 500u);
            EXPECT_LE(hitMismatches(own, tiled), 2u);
            EXPECT_LE(objectMismatches, 4u);
            EXPECT_EQ(rayNodes, 0u);
            // The list pass's own work is counted, on each tile's first pixel: with a BVH at
            // least its root per tile, without one every object up to an overflowing list's.
            ASSERT_EQ(builders, std::size_t{(size + 7) / 8} * ((size + 7) / 8));
            if (bvh == BvhKind::None) {
                EXPECT_LT(tiledBounds * 4, ownBounds); // a short list, not all 300
                EXPECT_GE(listBounds, builders * (gpu::kTileListSize + 1));
            } else {
                EXPECT_GE(listNodes, builders);
            }
        }
    }
}

// Columns of 400 spheres in 16 layers straight ahead, at each of the given heights: the patches
// that see a column touch more objects than kTileListSize. Aligned: each layer of a column seen
// through the same pixels (its offsets from the view axis and its radius grow with its distance
// from the camera, 8 units in front of the first layer), so that columns off the axis overflow too.
Scene sphereColumnScene(std::initializer_list<float> heights, bool aligned) {
    Scene scene = sphereScene(1.0f, 8.0f);
    scene.objects.clear();
    for (const float height : heights) {
        for (std::uint32_t i = 0; i < 400; ++i) {
            const float z = -0.3f * float(i / 25), grow = aligned ? (8.0f - z) / 8.0f : 1.0f;
            const float x = 0.1f * float(i % 5) - 0.2f, y = height + 0.1f * float(i / 5 % 5) - 0.2f;
            scene.objects.push_back({.type = PrimitiveType::Sphere, .params = {0.04f * grow}, .position = {x * grow, y * grow, z},
                                     .color = {1, 1, 0}});
        }
    }
    return scene;
}

// The tiled path traces in bands of rows when the image's lists would not fit the list buffer's
// budget (tile_bands.h): the same image and the same counters, pixel for pixel, as one band, here
// with a budget so small that every band is one row of trace workgroups, on an image whose sides
// are not multiples of the tile or patch size. In the second scene the patches that see its three
// columns overflow, in three bands, and their rays fall back to their own traversal.
TEST_F(RayCullTest, TiledPathInBandsTracesWhatOneBandTraces) {
    constexpr std::uint32_t kWidth = 101, kHeight = 203;
    const std::array scenes{randomScene({.count = 300, .seed = 3, .layout = RandomSceneOptions::Layout::Wall}),
                             sphereColumnScene({-2.0f, 0.0f, 2.0f}, true)};
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        SCOPED_TRACE("scene " + std::to_string(s));
        AccelerationOptions options;
        options.bvh = BvhKind::Box;
        options.traversal = Traversal::Ray;
        const PreparedScene prepared = prepareScene(scenes[s], options, gpu);
        const TraceVariant variant{.recordCost = true, .traversal = prepared.traversal, .path = TracePath::Tiled};
        ASSERT_EQ(planTileBands(kWidth, kHeight, kTileListBudgetBytes).count, 1u);
        ASSERT_EQ(planTileBands(kWidth, kHeight, 1).count, (kHeight + gpu::kTraceTileSize - 1) / gpu::kTraceTileSize);
        Renderer oneBand(gpu, prepared.scene, prepared.bounds, &*prepared.bvh);
        Renderer banded(gpu, prepared.scene, prepared.bounds, &*prepared.bvh, 1);
        const FrameResult expected = oneBand.render(scenes[s].cameras.front(), kWidth, kHeight, variant);
        const FrameResult actual = banded.render(scenes[s].cameras.front(), kWidth, kHeight, variant);
        EXPECT_GT(summarizeCosts(expected.costs, kWidth).hitPixels, 100u);
        EXPECT_EQ(actual.image.pixels, expected.image.pixels);
        ASSERT_EQ(actual.costs.size(), expected.costs.size());
        std::size_t differing = 0, ownTraversals = 0;
        for (std::size_t i = 0; i < expected.costs.size(); ++i) {
            differing += std::memcmp(&actual.costs[i], &expected.costs[i], sizeof(gpu::PixelCost)) != 0;
            ownTraversals += !isTileListBuilder(i, kWidth) && actual.costs[i].nodesVisited > 0;
        }
        EXPECT_EQ(differing, 0u);
        // Only a ray of an overflowed patch opens BVH nodes itself: the 16 of each column's
        // patch, less the one whose counters also hold its tile's list pass.
        if (s == 1) {
            EXPECT_GE(ownTraversals, 3u * 15u);
        } else {
            EXPECT_EQ(ownTraversals, 0u);
        }
    }
}

// hart-demo can ask for the tiled path with a traversal other than ray culling: it traces as the
// compute path does, with no list pass (whose work would show in the tiles' first pixels).
TEST_F(RayCullTest, TiledPathWithoutRayCullingTracesAsCompute) {
    const Scene scene = randomScene({.count = 40, .seed = 5, .layout = RandomSceneOptions::Layout::Wall});
    const auto compute = render(scene, BvhKind::Box, Traversal::Pruned, kSize, TracePath::Compute);
    const auto tiled = render(scene, BvhKind::Box, Traversal::Pruned, kSize, TracePath::Tiled);
    ASSERT_EQ(compute.size(), tiled.size());
    EXPECT_GT(summarizeCosts(compute, kSize).hitPixels, 500u);
    EXPECT_EQ(std::memcmp(compute.data(), tiled.data(), compute.size() * sizeof(gpu::PixelCost)), 0);
}

// A patch whose frustum touches more objects than kTileListSize falls back to each ray's own
// traversal, and still hits the same.
TEST_F(RayCullTest, TiledPathFallsBackWhenATileSeesTooManyObjects) {
    const Scene scene = sphereColumnScene({0.0f}, false);
    for (const BvhKind bvh : {BvhKind::None, BvhKind::Box}) {
        SCOPED_TRACE(std::string("bvh ") + optionName(bvh));
        const auto own = render(scene, bvh, Traversal::Ray, kSize);
        const auto tiled = render(scene, bvh, Traversal::Ray, kSize, TracePath::Tiled);
        ASSERT_GE(summarizeCosts(own, kSize).hitPixels, 10u);
        EXPECT_EQ(hitMismatches(own, tiled), 0u);
        // The fallback ran: a ray's own traversal opens nodes (BVH) or tests all 400 objects.
        std::uint32_t mostNodes = 0, mostBounds = 0;
        for (std::size_t i = 0; i < tiled.size(); ++i) {
            if (isTileListBuilder(i, kSize)) continue;
            mostNodes = std::max(mostNodes, tiled[i].nodesVisited);
            mostBounds = std::max(mostBounds, tiled[i].boundEvals);
        }
        if (bvh == BvhKind::Box) {
            EXPECT_GT(mostNodes, 0u);
        } else {
            EXPECT_GE(mostBounds, 400u);
        }
    }
}

// More overlapping bounds around one t than the candidate list holds: the step falls back to
// the full scene distance and still finds the same surface (the tiled path needs no fallback).
TEST_F(RayCullTest, MoreOverlappingObjectsThanTheListHolds) {
    Scene scene = sphereScene(1.0f, 6.0f);
    scene.objects.clear();
    for (std::uint32_t i = 0; i < 3 * gpu::kRayCullListSize; ++i) {
        const float a = 0.37f * float(i);
        scene.objects.push_back({.type = PrimitiveType::Torus, .params = {1.0f, 0.05f + 0.002f * float(i)},
                                 .position = {0.02f * std::cos(a), 0.02f * std::sin(a), 0.0f},
                                 .rotationDegrees = {7.0f * float(i), 11.0f * float(i), 0.0f}, .color = {0, 1, 0}});
    }
    const auto brute = render(scene, BvhKind::None, Traversal::Linear, kSize);
    ASSERT_GT(summarizeCosts(brute, kSize).hitPixels, 500u);
    for (const BvhKind bvh : {BvhKind::None, BvhKind::Box}) {
        const auto culled = render(scene, bvh, Traversal::Ray, kSize);
        EXPECT_LE(hitMismatches(brute, culled), 8u) << "bvh " << optionName(bvh);
        const CostSummary cost = summarizeCosts(culled, kSize);
        EXPECT_EQ(cost.stepLimitPixels, 0u);
        // The fallback ran: only a full-scene step evaluates more objects than the list holds.
        std::uint32_t mostEvals = 0;
        for (const gpu::PixelCost& c : culled) mostEvals = std::max(mostEvals, c.sdfEvals);
        EXPECT_GT(mostEvals, 2 * gpu::kRayCullListSize) << "bvh " << optionName(bvh);
        // The tiled path marches its patch's listed objects one at a time (list_march.glsl): no
        // candidate list, so no fallback, and the same surface.
        const auto tiled = render(scene, bvh, Traversal::Ray, kSize, TracePath::Tiled);
        EXPECT_LE(hitMismatches(brute, tiled), 8u) << "bvh " << optionName(bvh) << ", tiled";
        EXPECT_EQ(summarizeCosts(tiled, kSize).stepLimitPixels, 0u);
    }
}

// Rays straight down the Mandelbulb's y axis, where its trigonometry-free formula divides by
// x^2 + z^2 = 0, must still hit (they once met NaN distances and ended as flagged misses).
TEST_F(RayCullTest, MandelbulbDownItsAxisHasNoNonFiniteDistance) {
    Scene scene;
    scene.name = "mandelbulb-axis";
    scene.objects.push_back({.type = PrimitiveType::Mandelbulb, .params = {}, .color = {0, 0, 1}});
    scene.cameras.push_back({.name = "axis", .position = {0, 3, 0}, .forward = {0, -1, 0}, .up = {0, 0, 1}, .fovYDegrees = 60.0f});
    for (const Traversal traversal : {Traversal::Linear, Traversal::Ray}) {
        const auto costs = render(scene, BvhKind::None, traversal, 61); // odd: a pixel column on the axis
        const CostSummary cost = summarizeCosts(costs, 61);
        EXPECT_EQ(cost.nonFinitePixels, 0u) << optionName(traversal);
        EXPECT_TRUE(hit(costs[30 * 61 + 30])) << optionName(traversal) << ": the centre ray runs down the axis";
    }
}

TEST_F(RayCullTest, CameraInsideAnObjectHitsEveryPixel) {
    const Scene scene = sphereScene(10.0f, 1.0f);
    for (const BvhKind bvh : {BvhKind::None, BvhKind::Box}) {
        const CostSummary cost = summarizeCosts(render(scene, bvh, Traversal::Ray, 32), 32);
        EXPECT_EQ(cost.hitPixels, 32u * 32u);
        EXPECT_DOUBLE_EQ(cost.meanStepsHit, 1.0);
    }
}

TEST_F(RayCullTest, MaxStepsEndsRaysAndIsCounted) {
    Scene scene = sphereScene(1.0f, 4.0f);
    scene.march.maxSteps = 1;
    // The tiled path's list march hands rays that may reach the limit to the union march.
    for (const TracePath path : {TracePath::Fragment, TracePath::Tiled}) {
        SCOPED_TRACE(optionName(path));
        const auto costs = render(scene, BvhKind::None, Traversal::Ray, kSize, path);
        const CostSummary cost = summarizeCosts(costs, kSize);
        EXPECT_EQ(cost.hitPixels, 0u);
        for (const gpu::PixelCost& c : costs) EXPECT_LE(c.steps, 1u);
        EXPECT_GT(cost.stepLimitPixels, 0u);
    }
}

} // namespace
} // namespace hart
