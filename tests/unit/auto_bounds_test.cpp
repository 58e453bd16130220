// `--bounds auto`: the cost model on hand-made counters, and on the device that the choice is the
// modelled optimum over the fixed kinds, per type, made without renders where bounds cannot matter.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "render/auto_bounds.h"
#include "scene/primitive_table.h"
#include "scenegen/paper_scenes.h"
#include "render/renderer.h"
#include "render/scene_setup.h"
#include "scene/scene_json.h"

namespace hart {
namespace {

gpu::PixelCost pixel(std::uint32_t steps, std::uint32_t boundEvals = 0, std::uint32_t nodes = 0, std::uint32_t sdfWork = 0) {
    gpu::PixelCost c{};
    c.steps = steps;
    c.boundEvals = boundEvals;
    c.nodesVisited = nodes;
    c.sdfWork = sdfWork;
    return c;
}

TEST(ModelledFrameCost, PricesStepsBoundsNodesAndWeightedSdfWork) {
    // Two pixels: 10 steps, 4 bound evaluations and 2 node visits, SDF work of 3 evaluations at
    // cost 1; and an empty one. The mean per pixel.
    const std::vector<gpu::PixelCost> costs{pixel(10, 4, 2, 3 * gpu::kEvaluationCostScale), pixel(0)};
    EXPECT_DOUBLE_EQ(modelledFrameCost(costs), (10.0 * kMarchStepCost + 6.0 * kBoundEvaluationCost + 3.0) / 2.0);
    EXPECT_DOUBLE_EQ(modelledFrameCost({}), 0.0);
}

TEST(ModelledFrameCost, SdfWorkIsWeightedByPrimitiveType) {
    // The counting pass adds each evaluated object's cost (GpuObject.info.w) to sdfWork: the
    // Mandelbulb's evaluations weigh more than the octahedron's, the unit.
    EXPECT_EQ(primitiveInfo(PrimitiveType::Octahedron).evaluationCost, 1.0f);
    EXPECT_GT(primitiveInfo(PrimitiveType::Mandelbulb).evaluationCost, 1.5f);
}

class AutoBoundsTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u) << "validation messages were printed above"; }

    // Both bounds of every object, as --bounds auto computes them.
    PreparedScene prepared(const Scene& scene, BvhKind bvh = BvhKind::None, Traversal traversal = Traversal::Pruned) {
        AccelerationOptions options;
        options.bounds = BoundKind::Box; // computes every object's bounds
        options.bvh = bvh;
        options.traversal = traversal;
        return prepareScene(scene, options, gpu);
    }

    // The modelled cost of one fixed kind for every object, counted at the choice's size.
    double fixedCost(PreparedScene& p, BoundKind kind, const Camera& camera, const AutoBoundsChoice& choice) {
        for (SceneObject& object : p.scene.objects) object.bound = kind;
        Renderer renderer(gpu, p.scene, p.bounds, p.bvh ? &*p.bvh : nullptr);
        const FrameResult frame = renderer.render(camera, choice.calibrationWidth, choice.calibrationHeight,
                                                  {.recordCost = true, .traversal = p.traversal}, false);
        return modelledFrameCost(frame.costs);
    }

    GpuContext gpu{GpuContextOptions{}};
    std::vector<Scene> paper = paperScenes();
};

TEST_F(AutoBoundsTest, OneShapeGetsTheModelledCheapestOfTheThreeKinds) {
    for (const char* name : {"link", "mandelbulb"}) {
        PreparedScene p = prepared(*findPaperScene(paper, name));
        const Camera& camera = *p.scene.findCamera("normal");
        const CalibrationView view{.camera = &camera, .width = 600, .height = 600};
        const AutoBoundsChoice choice = chooseAutoBounds(gpu, p.scene, p.bounds, nullptr, Traversal::Linear, view);
        ASSERT_EQ(choice.perType.size(), 1u);
        EXPECT_EQ(choice.calibrationRenders, 3u);
        EXPECT_EQ(choice.calibrationWidth, 160u);
        EXPECT_EQ(p.scene.objects.front().bound, choice.perType.front().bound);
        const BoundKind chosen = choice.perType.front().bound;

        double best = 1e30;
        BoundKind cheapest = BoundKind::None;
        for (const BoundKind kind : {BoundKind::None, BoundKind::Sphere, BoundKind::Box}) {
            const double c = fixedCost(p, kind, camera, choice);
            if (kind == BoundKind::None) {
                EXPECT_DOUBLE_EQ(c, choice.modelledCostWithoutBounds) << name;
            }
            if (c < best) {
                best = c;
                cheapest = kind;
            }
        }
        EXPECT_EQ(chosen, cheapest) << name;
        EXPECT_DOUBLE_EQ(choice.modelledCost, best) << name;
    }
}

TEST_F(AutoBoundsTest, TheMandelbulbIsWorthABoundAndTheLinkIsNot) {
    // The fitted costs say so: a Mandelbulb evaluation costs 1.75 units, so skipping it outside a
    // bound pays; a link's (0.9) is less than what a bound's evaluation and extra steps add.
    for (const auto& [name, expected] : {std::pair{"mandelbulb", BoundKind::Sphere}, std::pair{"link", BoundKind::None}}) {
        PreparedScene p = prepared(*findPaperScene(paper, name));
        const CalibrationView view{.camera = p.scene.findCamera("normal"), .width = 600, .height = 600};
        EXPECT_EQ(chooseAutoBounds(gpu, p.scene, p.bounds, nullptr, Traversal::Linear, view).perType.front().bound, expected) << name;
    }
}

TEST_F(AutoBoundsTest, MixedSceneDecidesPerTypeAndNeverModelsWorseThanNoBounds) {
    PreparedScene p = prepared(*findPaperScene(paper, "high"), BvhKind::Box);
    const CalibrationView view{.camera = p.scene.findCamera("close"), .width = 600, .height = 600};
    const AutoBoundsChoice choice = chooseAutoBounds(gpu, p.scene, p.bounds, &*p.bvh, Traversal::Pruned, view);
    EXPECT_LE(choice.modelledCost, choice.modelledCostWithoutBounds);
    EXPECT_EQ(choice.calibrationRenders, 1u + 2u * choice.perType.size());
    for (const SceneObject& object : p.scene.objects) {
        const auto t = std::find_if(choice.perType.begin(), choice.perType.end(), [&](const auto& c) { return c.type == object.type; });
        ASSERT_NE(t, choice.perType.end());
        EXPECT_EQ(object.bound, t->bound);
    }
    // The same inputs give the same choice: it rests on counters only.
    PreparedScene again = prepared(*findPaperScene(paper, "high"), BvhKind::Box);
    const AutoBoundsChoice second = chooseAutoBounds(gpu, again.scene, again.bounds, &*again.bvh, Traversal::Pruned, view);
    EXPECT_EQ(toJson(second), toJson(choice));
}

// Each candidate of --bounds auto rewrites the object records in place (Renderer::updateObjects),
// which rebuilds no CSG group's program or pruning grid: a frame after it is the frame a renderer
// made for those bounds draws, image and counters, grids and all (a group that lost its grid word
// evaluates its whole tree: the same image at many more evaluations). Two groups and a sphere
// under a BVH, so that the records' order is the BVH's, not the scene's.
TEST_F(AutoBoundsTest, UpdatedBoundsRenderAsANewRendererAndGroupsKeepTheirGrids) {
    Scene scene = loadScene(std::filesystem::path(HART_TEST_DATA_DIR) / "scenes" / "lp" / "trees.json");
    scene.objects.push_back(scene.objects.front());
    scene.objects.back().position.x += 0.6f;
    SceneObject sphere;
    sphere.type = PrimitiveType::Sphere;
    sphere.params = {0.25f};
    sphere.position = {-0.7f, 0.1f, 0.0f};
    scene.objects.push_back(sphere);
    PreparedScene p = prepared(scene, BvhKind::Box);
    ASSERT_TRUE(p.bvh);
    const Camera& camera = p.scene.cameras.front();
    const TraceVariant counting{.recordCost = true, .traversal = Traversal::Pruned};
    for (SceneObject& object : p.scene.objects) object.bound = BoundKind::None;
    Renderer updated(gpu, p.scene, p.bounds, &*p.bvh);
    const FrameResult before = updated.render(camera, 48, 32, counting);
    for (SceneObject& object : p.scene.objects) object.bound = BoundKind::Box;
    updated.updateObjects(p.bounds, &*p.bvh);
    const FrameResult after = updated.render(camera, 48, 32, counting);
    Renderer fresh(gpu, p.scene, p.bounds, &*p.bvh);
    const FrameResult expected = fresh.render(camera, 48, 32, counting);
    EXPECT_TRUE(after.image.pixels == expected.image.pixels) << "the image differs from a new renderer's";
    ASSERT_EQ(after.costs.size(), expected.costs.size());
    EXPECT_EQ(std::memcmp(after.costs.data(), expected.costs.data(), after.costs.size() * sizeof(gpu::PixelCost)), 0);
    EXPECT_GT(updated.csgPruningStats().cells, 0u);
    // The box changed the work (its bound tests), so the rewrite was read; and the frame hit
    // all three objects.
    std::uint64_t boundsBefore = 0, boundsAfter = 0;
    std::set<std::uint32_t> objectsHit;
    for (const gpu::PixelCost& c : before.costs) boundsBefore += c.boundEvals;
    for (const gpu::PixelCost& c : after.costs) {
        boundsAfter += c.boundEvals;
        if (c.flags & gpu::kCostHit) objectsHit.insert(c.objectIndex);
    }
    EXPECT_NE(boundsBefore, boundsAfter);
    EXPECT_EQ(objectsHit.size(), 3u);
}

// The device weights each evaluation by its object's cost: over a frame of the Mandelbulb, the SDF
// work is its evaluations times the Mandelbulb's cost, in 1/kEvaluationCostScale units.
TEST_F(AutoBoundsTest, CountingPassWeighsEachEvaluationByItsType) {
    PreparedScene p = prepared(*findPaperScene(paper, "mandelbulb"));
    Renderer renderer(gpu, p.scene, p.bounds);
    const FrameResult frame = renderer.render(*p.scene.findCamera("normal"), 64, 64, {.recordCost = true}, false);
    std::uint64_t evals = 0, work = 0;
    for (const gpu::PixelCost& c : frame.costs) {
        evals += c.sdfEvals;
        work += c.sdfWork;
    }
    const auto weight = static_cast<std::uint64_t>(std::lround(primitiveInfo(PrimitiveType::Mandelbulb).evaluationCost * gpu::kEvaluationCostScale));
    ASSERT_GT(evals, 0u);
    EXPECT_EQ(weight, 28u);
    EXPECT_EQ(work, evals * weight);
}

TEST_F(AutoBoundsTest, RayCullingNeedsNoCalibration) {
    PreparedScene p = prepared(*findPaperScene(paper, "mandelbulb"));
    const AutoBoundsChoice choice = chooseAutoBounds(gpu, p.scene, p.bounds, nullptr, Traversal::Ray, {});
    EXPECT_EQ(choice.calibrationRenders, 0u);
    EXPECT_FALSE(choice.reason.empty());
    EXPECT_EQ(p.scene.objects.front().bound, BoundKind::None);
}

} // namespace
} // namespace hart
