// Renders on the real device (lavapipe in CI) and checks what is known without a golden image:
// analytic pixel counts, determinism, and the counting pass. Validation is on (HART_VALIDATION=1
// from ctest) and every test fails on any validation message.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "measure/cost_summary.h"
#include "gpu/gpu_context.h"
#include "render/renderer.h"
#include "render/scene_setup.h"

namespace hart {
namespace {

class RenderTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u) << "validation messages were printed above"; }

    GpuContext gpu{GpuContextOptions{}};
};

// One sphere of radius r at the origin, camera on +z at distance D looking at it.
Scene sphereScene(float radius, float distance, float fovY) {
    Scene scene;
    scene.name = "sphere";
    scene.objects.push_back({.type = PrimitiveType::Sphere, .params = {radius}, .color = {1, 0, 0}});
    scene.cameras.push_back({.name = "axis", .position = {0, 0, distance}, .forward = {0, 0, -1}, .fovYDegrees = fovY});
    return scene;
}

TEST_F(RenderTest, SphereCoversTheAnalyticPixelCount) {
    const float r = 1.0f, D = 4.0f, fov = 60.0f;
    const std::uint32_t W = 200, H = 200;
    const Scene scene = sphereScene(r, D, fov);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const FrameResult frame = renderer.render(scene.cameras[0], W, H, {.recordCost = true});
    const CostSummary cost = summarizeCosts(frame.costs, W);

    // A ray through image-plane point (cx, cy) at unit depth hits the sphere iff its angle to the
    // axis is below asin(r / D): cx^2 + cy^2 < r^2 / (D^2 - r^2). The disc covers pi k^2 of the
    // plane, and a pixel covers (2 tan(fov/2) / H)^2 of it.
    const double k2 = double(r) * r / (double(D) * D - double(r) * r);
    const double pixelSide = 2.0 * std::tan(fov * M_PI / 360.0) / H;
    const double expected = M_PI * k2 / (pixelSide * pixelSide);
    EXPECT_NEAR(double(cost.hitPixels), expected, 0.01 * expected) << "closed form " << expected;
    EXPECT_EQ(cost.hitPixels + cost.missPixels, W * H);
    EXPECT_EQ(cost.stepLimitPixels, 0u);
    EXPECT_EQ(cost.nonFinitePixels, 0u);
    // Rays through the disc's centre reach the sphere in very few steps: the march is sphere tracing.
    EXPECT_LT(cost.meanStepsHit, 10.0);
    EXPECT_GT(cost.meanStepsHit, 1.0);
}

// A renderer made after another (the next bench case, hart-demo's next scene) takes the
// pipelines the first built from the device's store, and draws with them what the first drew:
// another variant, or a scene specialised otherwise, gets its own.
TEST_F(RenderTest, LaterRenderersUseThePipelinesTheFirstBuilt) {
    const Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    const TraceVariant lit{.shading = Shading::Lit};
    Rgba8Image first;
    {
        Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
        first = renderer.render(scene.cameras[0], 64, 48, lit).image;
    }
    const std::size_t built = gpu.pipelines->size();
    Renderer again(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    EXPECT_EQ(again.render(scene.cameras[0], 64, 48, lit).image.pixels, first.pixels);
    EXPECT_EQ(gpu.pipelines->size(), built);
    again.render(scene.cameras[0], 64, 48, {.shading = Shading::Steps});
    EXPECT_EQ(gpu.pipelines->size(), built + 1);

    Scene twoTypes = scene;
    twoTypes.objects.push_back({.type = PrimitiveType::Box, .params = {0.2f, 0.2f, 0.2f}, .position = {2, 0, 0}, .color = {0, 1, 0}});
    Renderer other(gpu, twoTypes, computeObjectBounds(twoTypes, BoundEstimator::Auto, gpu));
    other.render(twoTypes.cameras[0], 64, 48, lit);
    EXPECT_EQ(gpu.pipelines->size(), built + 2);
}

TEST_F(RenderTest, SameSceneRendersBitIdenticalTwice) {
    const Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const FrameResult a = renderer.render(scene.cameras[0], 64, 48, {.shading = Shading::Lit, .recordCost = true});
    const FrameResult b = renderer.render(scene.cameras[0], 64, 48, {.shading = Shading::Lit, .recordCost = true});
    EXPECT_EQ(a.image.pixels, b.image.pixels);
    ASSERT_EQ(a.costs.size(), b.costs.size());
    for (std::size_t i = 0; i < a.costs.size(); ++i) {
        ASSERT_EQ(a.costs[i].steps, b.costs[i].steps) << "pixel " << i;
        ASSERT_EQ(a.costs[i].flags, b.costs[i].flags) << "pixel " << i;
    }
}

TEST_F(RenderTest, CountingPassLeavesTheImageUnchanged) {
    const Scene scene = sphereScene(1.0f, 3.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const FrameResult timed = renderer.render(scene.cameras[0], 50, 50, {.recordCost = false});
    const FrameResult counted = renderer.render(scene.cameras[0], 50, 50, {.recordCost = true});
    EXPECT_EQ(timed.image.pixels, counted.image.pixels);
    EXPECT_TRUE(timed.costs.empty());
    EXPECT_EQ(counted.costs.size(), 2500u);
    EXPECT_GT(timed.gpuMs, 0.0);
    EXPECT_TRUE(std::isfinite(timed.gpuMs));
}

TEST_F(RenderTest, HitAndMissPixelsHaveTheirColours) {
    const Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const FrameResult frame = renderer.render(scene.cameras[0], 40, 40, {.shading = Shading::Paper});
    auto pixel = [&](std::uint32_t x, std::uint32_t y) { return &frame.image.pixels[(y * 40 + x) * 4]; };
    const std::uint8_t* corner = pixel(0, 0);
    EXPECT_EQ(corner[0], 255);
    EXPECT_EQ(corner[1], 255);
    EXPECT_EQ(corner[2], 255); // white background
    const std::uint8_t* centre = pixel(20, 20);
    EXPECT_EQ(centre[0], 255); // red, brightened by steps * 0.04 then normalized
    EXPECT_LT(centre[1], 128);
    EXPECT_EQ(centre[1], centre[2]);
}

TEST_F(RenderTest, ComputePathMatchesTheFragmentPath) {
    const Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu, true));
    // 61x37: partial 8x8 tiles on both edges.
    for (const Traversal traversal : {Traversal::Linear, Traversal::Ray}) {
        const TraceVariant fragment{.shading = Shading::Lit, .recordCost = true, .traversal = traversal};
        TraceVariant compute = fragment;
        compute.path = TracePath::Compute;
        const FrameResult a = renderer.render(scene.cameras[0], 61, 37, fragment);
        const FrameResult b = renderer.render(scene.cameras[0], 61, 37, compute);
        EXPECT_EQ(a.image.pixels, b.image.pixels) << optionName(traversal);
        ASSERT_EQ(a.costs.size(), b.costs.size());
        for (std::size_t i = 0; i < a.costs.size(); ++i) {
            ASSERT_EQ(a.costs[i].steps, b.costs[i].steps) << "pixel " << i;
            ASSERT_EQ(a.costs[i].sdfEvals, b.costs[i].sdfEvals) << "pixel " << i;
        }
        EXPECT_GT(b.gpuMs, 0.0);
    }
}

// Scenes of up to kSmallSceneObjectsMax objects get pipelines that index their objects by
// constants (scene_distance.glsl kSmallObjectCount); with more objects the same loops index by
// counter. Each small scene must trace as it does among objects that can never be reached: far
// behind the camera, they add a fifth object and so take it past the small-scene pipelines.
TEST_F(RenderTest, SmallScenesTraceAsAmongMoreObjects) {
    const std::vector<SceneObject> visible{
        {.type = PrimitiveType::Sphere, .params = {0.6f}, .position = {-1.2f, 0.6f, 0}, .color = {1, 0, 0}},
        {.type = PrimitiveType::Box, .params = {0.4f, 0.5f, 0.4f}, .position = {1.2f, 0.6f, 0}, .rotationDegrees = {20, 30, 0}, .color = {0, 1, 0}},
        {.type = PrimitiveType::Torus, .params = {0.6f, 0.2f}, .position = {-1.2f, -0.8f, 0}, .rotationDegrees = {60, 0, 0}, .color = {0, 0, 1}},
        {.type = PrimitiveType::Octahedron, .params = {0.7f}, .position = {1.2f, -0.8f, 0}, .color = {1, 1, 0}},
    };
    static_assert(gpu::kSmallSceneObjectsMax == 4, "one scene per small count below");
    for (std::size_t count = 1; count <= visible.size(); ++count) {
        Scene small = sphereScene(1.0f, 5.0f, 60.0f);
        small.objects.assign(visible.begin(), visible.begin() + static_cast<std::ptrdiff_t>(count));
        Scene padded = small;
        while (padded.objects.size() <= gpu::kSmallSceneObjectsMax) {
            padded.objects.push_back({.type = PrimitiveType::Sphere, .params = {0.5f}, .position = {0, 0, 200.0f + float(padded.objects.size())}});
        }
        Renderer smallRenderer(gpu, small, computeObjectBounds(small, BoundEstimator::Auto, gpu, true));
        Renderer paddedRenderer(gpu, padded, computeObjectBounds(padded, BoundEstimator::Auto, gpu, true));
        for (const Traversal traversal : {Traversal::Linear, Traversal::Ray}) {
            SCOPED_TRACE(std::to_string(count) + " objects, " + std::string(optionName(traversal)));
            const TraceVariant variant{.shading = Shading::Lit, .recordCost = true, .traversal = traversal};
            const FrameResult a = smallRenderer.render(small.cameras[0], 128, 96, variant);
            const FrameResult b = paddedRenderer.render(padded.cameras[0], 128, 96, variant);
            EXPECT_EQ(a.image.pixels, b.image.pixels);
            ASSERT_EQ(a.costs.size(), b.costs.size());
            std::size_t hits = 0;
            for (std::size_t i = 0; i < a.costs.size(); ++i) {
                ASSERT_EQ(a.costs[i].steps, b.costs[i].steps) << "pixel " << i;
                ASSERT_EQ(a.costs[i].flags, b.costs[i].flags) << "pixel " << i;
                ASSERT_EQ(a.costs[i].objectIndex, b.costs[i].objectIndex) << "pixel " << i;
                hits += (a.costs[i].flags & gpu::kCostHit) != 0u;
            }
            EXPECT_GT(hits, 50u * count); // every object is in view
        }
    }
}

// hart bench's floor: the trivial passes trace nothing (the sphere in front of the camera leaves
// no trace), on every path alike, and write what they say they write.
TEST_F(RenderTest, TrivialPassesTraceNothing) {
    const Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const std::uint32_t W = 33, H = 21;
    for (const TracePath path : {TracePath::Fragment, TracePath::Compute, TracePath::Tiled}) {
        const FrameResult constant = renderer.render(scene.cameras[0], W, H, {.traversal = Traversal::Ray, .path = path, .trivial = TrivialPass::Constant});
        for (std::size_t i = 0; i < constant.image.pixels.size(); ++i) {
            ASSERT_EQ(constant.image.pixels[i], 255) << optionName(path) << ": byte " << i << " is not the white background";
        }
        const FrameResult rays = renderer.render(scene.cameras[0], W, H, {.traversal = Traversal::Ray, .path = path, .trivial = TrivialPass::Rays});
        // The centre pixel's ray is the camera's forward, (0, 0, -1): 0.5 + 0.5 * it is (0.5, 0.5, 0).
        const std::uint8_t* centre = &rays.image.pixels[((H / 2) * W + W / 2) * 4];
        EXPECT_NEAR(centre[0], 128, 1) << optionName(path);
        EXPECT_NEAR(centre[1], 128, 1) << optionName(path);
        EXPECT_EQ(centre[2], 0) << optionName(path);
        // The top-left pixel's ray points left (-x) and up (+y).
        EXPECT_LT(rays.image.pixels[0], centre[0]) << optionName(path);
        EXPECT_GT(rays.image.pixels[1], centre[1]) << optionName(path);
        EXPECT_GT(rays.gpuMs, 0.0);
    }
    EXPECT_THROW(renderer.render(scene.cameras[0], W, H, {.recordCost = true, .trivial = TrivialPass::Rays}), std::logic_error);
}

// Over-relaxed steps save steps and keep the hits: a thin torus in front of a sphere, where a
// relaxed step could jump over the torus's tube unless the overlap test steps back.
TEST_F(RenderTest, OverRelaxationSavesStepsAndKeepsTheHits) {
    Scene scene = sphereScene(1.0f, 5.0f, 60.0f);
    scene.objects.push_back({.type = PrimitiveType::Torus, .params = {1.3f, 0.02f}, .position = {0, 0, 1.5f},
                             .rotationDegrees = {90, 0, 0}, .color = {0, 0, 1}});
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const FrameResult plain = renderer.render(scene.cameras[0], 128, 128, {.recordCost = true});
    scene.march.relaxation = 0.6f; // the renderer reads the scene's march settings every frame
    const FrameResult relaxed = renderer.render(scene.cameras[0], 128, 128, {.recordCost = true});
    std::size_t mismatches = 0, torusHits = 0;
    for (std::size_t i = 0; i < plain.costs.size(); ++i) {
        const bool a = plain.costs[i].flags & gpu::kCostHit, b = relaxed.costs[i].flags & gpu::kCostHit;
        mismatches += a != b;
        torusHits += a && plain.costs[i].objectIndex == 1u;
        if (a && b) {
            EXPECT_EQ(plain.costs[i].objectIndex, relaxed.costs[i].objectIndex) << "pixel " << i;
        }
    }
    EXPECT_GT(torusHits, 100u);
    EXPECT_LE(mismatches, 2u);
    EXPECT_LT(summarizeCosts(relaxed.costs, 128).stepsPerPixel, 0.95 * summarizeCosts(plain.costs, 128).stepsPerPixel);
}

TEST_F(RenderTest, CameraInsideAnObjectHitsEveryPixel) {
    const Scene scene = sphereScene(10.0f, 1.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const CostSummary cost = summarizeCosts(renderer.render(scene.cameras[0], 32, 32, {.recordCost = true}).costs, 32);
    EXPECT_EQ(cost.hitPixels, 32u * 32u);
    EXPECT_DOUBLE_EQ(cost.meanStepsHit, 1.0);
}

TEST_F(RenderTest, MaxStepsEndsRaysAndIsCounted) {
    Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    scene.march.maxSteps = 2;
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const CostSummary cost = summarizeCosts(renderer.render(scene.cameras[0], 32, 32, {.recordCost = true}).costs, 32);
    EXPECT_EQ(cost.hitPixels, 0u);
    EXPECT_EQ(cost.stepLimitPixels, 32u * 32u);
    EXPECT_DOUBLE_EQ(cost.meanStepsMiss, 2.0);
}

TEST_F(RenderTest, ImageLargerThanTheDeviceLimitIsRefused) {
    const Scene scene = sphereScene(1.0f, 4.0f, 60.0f);
    Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
    const std::uint32_t tooWide = gpu.info.maxImageDimension2D + 1;
    try {
        renderer.render(scene.cameras[0], tooWide, 8, {});
        FAIL() << "accepted a " << tooWide << " pixel wide image";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(gpu.info.maxImageDimension2D)), std::string::npos) << e.what();
    }
}

TEST_F(RenderTest, DeviceInfoIsReported) {
    EXPECT_FALSE(gpu.info.name.empty());
    EXPECT_FALSE(gpu.info.driver.empty());
    EXPECT_GT(gpu.info.timestampValidBits, 0u);
    if (gpu.info.isLavapipe) {
        EXPECT_GE(gpu.info.mesaMajor, 25) << "tools/install-deps.sh installs Mesa 25 from bookworm-backports";
    }
}

} // namespace
} // namespace hart
