// The BVH traversals on the device, through the scene probe (the real shader code), against
// brute force: pruned == paper <= nearest <= brute force, and all equal near a surface.
// These hold for exact SDFs, whose value is never below the distance to any bound around them.
// The Mandelbulb's distance estimate is far below its true distance, so a node's (true) bound
// distance can exceed it; its scenes (High) are checked through images in the golden tests.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "measure/cost_summary.h"
#include "tools/image_diff.h"
#include "scenegen/paper_scenes.h"
#include "scene/primitive_extent.h"
#include "scenegen/random_scene.h"
#include "render/renderer.h"
#include "render/scene_probe.h"
#include "render/scene_setup.h"

namespace hart {
namespace {

struct BvhConfig {
    const char* name;
    BvhKind kind;
    BvhBuildMethod build;
};
constexpr BvhConfig kConfigs[] = {
    {"box/binned", BvhKind::Box, BvhBuildMethod::BinnedSah},
    {"sphere/binned", BvhKind::Sphere, BvhBuildMethod::BinnedSah},
    {"box/paper", BvhKind::Box, BvhBuildMethod::Paper},
    {"sphere/paper", BvhKind::Sphere, BvhBuildMethod::Paper},
};

// Points spread over the scene's world box grown by a quarter on each side.
std::vector<glm::vec3> samplePoints(const Scene& scene, std::size_t count, std::uint32_t seed) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const SceneObject& o : scene.objects) {
        const Aabb b = worldAabb(o);
        lo = glm::min(lo, b.min);
        hi = glm::max(hi, b.max);
    }
    const glm::vec3 pad = 0.25f * (hi - lo) + 0.1f;
    lo -= pad;
    hi += pad;
    std::mt19937 rng(seed);
    std::vector<glm::vec3> points(count);
    for (glm::vec3& p : points) {
        for (int k = 0; k < 3; ++k) p[k] = lo[k] + (hi[k] - lo[k]) * static_cast<float>(rng() >> 8) / 16777216.0f;
    }
    return points;
}

class BvhTraversalTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u); }

    // Every traversal at every point: pruned == paper <= nearest <= brute force (nearest opens
    // every interior node the paper's query stops at); where brute force is within the
    // threshold of a surface, all are equal.
    void checkScene(const Scene& scene, float boundThreshold, std::size_t pointCount) {
        for (const BvhConfig& config : kConfigs) {
            if (config.build == BvhBuildMethod::Paper && scene.objects.size() > 1000) continue; // O(N^2) builder
            AccelerationOptions options;
            options.bvh = config.kind;
            options.bvhBuild = config.build;
            options.boundThreshold = boundThreshold;
            const PreparedScene prepared = prepareScene(scene, options, gpu);
            SceneProbe probe(gpu, prepared);
            const std::vector<glm::vec3> points = samplePoints(scene, pointCount, 7);
            const std::vector<float> brute = probe.distances(points, Traversal::Linear);
            const std::vector<float> paper = probe.distances(points, Traversal::Paper);
            const std::vector<float> pruned = probe.distances(points, Traversal::Pruned);
            const std::vector<float> nearest = probe.distances(points, Traversal::Nearest);
            std::size_t nearSurface = 0, larger = 0, disagree = 0, unordered = 0, unequalNear = 0;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const float tolerance = 1e-5f * (1.0f + std::abs(brute[i]));
                if (paper[i] > brute[i] + tolerance || pruned[i] > brute[i] + tolerance || nearest[i] > brute[i] + tolerance) ++larger;
                if (std::abs(paper[i] - pruned[i]) > tolerance) ++disagree;
                if (paper[i] > nearest[i] + tolerance) ++unordered;
                if (brute[i] < boundThreshold) {
                    ++nearSurface;
                    if (std::abs(pruned[i] - brute[i]) > tolerance || std::abs(paper[i] - brute[i]) > tolerance ||
                        std::abs(nearest[i] - brute[i]) > tolerance) {
                        ++unequalNear;
                    }
                }
            }
            SCOPED_TRACE(scene.name + " " + config.name);
            EXPECT_EQ(larger, 0u) << "BVH distance above brute force";
            EXPECT_EQ(disagree, 0u) << "pruned and paper traversals disagree";
            EXPECT_EQ(unordered, 0u) << "the paper's query above the nearest one";
            EXPECT_EQ(unequalNear, 0u) << "not equal to brute force near a surface (" << nearSurface << " such points)";
        }
    }

    GpuContext gpu{GpuContextOptions{}};
};

// A random scene of exact SDFs only: its Mandelbulbs (about 1%) become spheres of their size.
Scene exactRandomScene(const RandomSceneOptions& options) {
    Scene scene = randomScene(options);
    for (SceneObject& o : scene.objects) {
        if (o.type == PrimitiveType::Mandelbulb) {
            o.type = PrimitiveType::Sphere;
            o.params = {1.1f};
        }
    }
    return scene;
}

TEST_F(BvhTraversalTest, PaperScenesLowAndMedium) {
    const std::vector<Scene> scenes = paperScenes();
    for (const char* name : {"low", "medium"}) checkScene(*findPaperScene(scenes, name), 0.5f, 10000);
}

TEST_F(BvhTraversalTest, RandomScenesEveryLayout) {
    using Layout = RandomSceneOptions::Layout;
    for (Layout layout : {Layout::Grid, Layout::Uniform, Layout::Clustered}) {
        for (std::size_t count : {1u, 7u, 100u, 1000u}) {
            checkScene(exactRandomScene({.count = count, .seed = 3, .layout = layout, .nonOverlapping = false}), 0.5f, 10000);
        }
    }
}

TEST_F(BvhTraversalTest, TenThousandObjects) {
    checkScene(exactRandomScene({.count = 10000, .seed = 5, .layout = RandomSceneOptions::Layout::Uniform, .nonOverlapping = true}),
               0.5f, 10000);
}

TEST_F(BvhTraversalTest, PaperThresholdStillNeverAboveBruteForce) {
    const std::vector<Scene> scenes = paperScenes();
    checkScene(*findPaperScene(scenes, "medium"), 0.001f, 10000);
}

// Rendering through the BVH draws the same image as brute force (lit shading shows geometry only).
TEST_F(BvhTraversalTest, RandomSceneImagesMatchBruteForce) {
    const Scene scene = randomScene({.count = 300, .seed = 11, .layout = RandomSceneOptions::Layout::Clustered, .nonOverlapping = true});
    const Camera& camera = scene.cameras.front();
    auto render = [&](BvhKind kind, Traversal traversal) {
        AccelerationOptions options;
        options.bvh = kind;
        options.traversal = traversal;
        const PreparedScene prepared = prepareScene(scene, options, gpu);
        Renderer renderer(gpu, prepared.scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr);
        return renderer.render(camera, 96, 96, {.shading = Shading::Lit, .recordCost = true, .traversal = prepared.traversal});
    };
    auto toFloat = [](const Rgba8Image& image) {
        imgdiff::FloatImage f{static_cast<int>(image.width), static_cast<int>(image.height), {}};
        for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
            for (int k = 0; k < 3; ++k) f.rgb.push_back(image.pixels[i + static_cast<std::size_t>(k)] / 255.0f);
        }
        return f;
    };
    const FrameResult brute = render(BvhKind::None, Traversal::Linear);
    const CostSummary bruteCost = summarizeCosts(brute.costs, brute.image.width);
    ASSERT_GT(bruteCost.hitPixels, 300u);
    for (auto [kind, traversal] : {std::pair{BvhKind::Box, Traversal::Pruned}, std::pair{BvhKind::Sphere, Traversal::Paper},
                                   std::pair{BvhKind::Box, Traversal::Nearest}}) {
        const FrameResult accelerated = render(kind, traversal);
        const CostSummary cost = summarizeCosts(accelerated.costs, accelerated.image.width);
        EXPECT_NEAR(double(cost.hitPixels), double(bruteCost.hitPixels), 8.0);
        EXPECT_LT(cost.sdfEvalsPerPixel, bruteCost.sdfEvalsPerPixel / 10.0) << "the BVH should save most evaluations";
        const imgdiff::DiffStats diff = imgdiff::diffImages(toFloat(accelerated.image), toFloat(brute.image), imgdiff::kDefaultPixelThreshold);
        EXPECT_LE(diff.badPixelFraction, imgdiff::kDefaultBadPixelTolerance) << diff.badPixels << " pixels differ";
    }
}

} // namespace
} // namespace hart
