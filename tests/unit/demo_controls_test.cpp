// hart-demo's window-free parts: the camera controller, the reload watch, the settings' lists.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "render/camera.h"
#include "demo/camera_controller.h"
#include "demo/demo_settings.h"
#include "demo/file_watch.h"
#include "demo/scene_builder.h"
#include "scene/scene_json.h"

namespace hart {
namespace {

// The paper's close camera as hart-scenegen writes it: focal length |F|, mirrored.
Camera paperCamera() {
    const glm::vec3 forward{-0.35f, -0.2f, -1.0f};
    return Camera{.name = "close", .position = {0.9f, 0.8f, 2.0f}, .forward = forward, .up = {0.0f, 1.0f, 0.0f},
                  .fovYDegrees = 90.0f, .focalLength = glm::length(forward), .mirrored = true};
}

// The same place and view with hart's own camera: focal length 1, not mirrored.
Camera plainCamera() {
    Camera camera = paperCamera();
    camera.name = "plain";
    camera.focalLength = 1.0f;
    camera.mirrored = false;
    return camera;
}

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(DemoCameraController, UntouchedGivesTheStartCameraBitForBit) {
    const Camera start = paperCamera();
    const CameraController controller(start, 2.0f);
    EXPECT_FALSE(controller.moved());
    EXPECT_EQ(controller.camera().position, start.position);
    EXPECT_EQ(controller.camera().forward, start.forward);
    EXPECT_EQ(controller.camera().up, start.up);
    EXPECT_EQ(controller.camera().fovYDegrees, start.fovYDegrees);
    EXPECT_EQ(controller.camera().focalLength, start.focalLength); // |F| = 1.078 sets the paper's field of view
    EXPECT_EQ(controller.camera().mirrored, start.mirrored);
}

TEST(DemoCameraController, OrbitKeepsThePivotItsDistanceAndTheFieldOfView) {
    const Camera start = paperCamera();
    CameraController controller(start, 3.0f);
    const glm::vec3 pivot = start.position + glm::normalize(start.forward) * 3.0f;
    controller.orbit({0.7f, 0.3f});
    const Camera& c = controller.camera();
    EXPECT_TRUE(controller.moved());
    EXPECT_NEAR(glm::length(c.forward), glm::length(start.forward), 1e-5f);
    EXPECT_NEAR(glm::distance(c.position, pivot), 3.0f, 1e-4f);
    expectNear(c.position + glm::normalize(c.forward) * 3.0f, pivot);
    EXPECT_GT(glm::distance(c.position, start.position), 0.5f);
}

// Mirrored or not, a turn to the right turns towards what the image shows on its right.
TEST(DemoCameraController, TurningRightAndUpFollowsTheImage) {
    for (const Camera& start : {paperCamera(), plainCamera()}) {
        CameraController controller(start, 2.0f);
        const CameraBasis before = cameraBasis(controller.camera());
        const glm::vec3 d0 = glm::normalize(before.forward);
        controller.look({0.1f, 0.0f});
        EXPECT_GT(glm::dot(glm::normalize(controller.camera().forward) - d0, before.right), 0.0f) << start.name; // the image's right
        const glm::vec3 d1 = glm::normalize(controller.camera().forward);
        const CameraBasis mid = cameraBasis(controller.camera());
        controller.look({0.0f, 0.1f});
        EXPECT_GT(glm::dot(glm::normalize(controller.camera().forward) - d1, mid.up), 0.0f) << start.name; // the image's top
        expectNear(controller.camera().position, start.position); // look turns in place
    }
}

TEST(DemoCameraController, PitchStopsShortOfTheUpAxis) {
    CameraController controller(paperCamera(), 2.0f);
    for (int i = 0; i < 100; ++i) controller.orbit({0.0f, 0.5f});
    const glm::vec3 d = glm::normalize(controller.camera().forward);
    EXPECT_LT(glm::dot(d, glm::vec3(0.0f, 1.0f, 0.0f)), std::sin(glm::radians(88.5f)));
    const CameraBasis basis = cameraBasis(controller.camera());
    for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(std::isfinite(basis.right[k]));
        EXPECT_TRUE(std::isfinite(basis.up[k]));
    }
}

TEST(DemoCameraController, ZoomMovesAlongTheViewTowardsThePivot) {
    const Camera start = paperCamera();
    CameraController controller(start, 4.0f);
    controller.zoom(2.0f);
    EXPECT_NEAR(controller.pivotDistance(), 4.0f * 0.85f * 0.85f, 1e-4f);
    EXPECT_EQ(controller.camera().forward, start.forward);
    const glm::vec3 moved = controller.camera().position - start.position;
    EXPECT_NEAR(glm::length(moved), 4.0f * (1.0f - 0.85f * 0.85f), 1e-4f);
    EXPECT_NEAR(glm::dot(glm::normalize(moved), glm::normalize(start.forward)), 1.0f, 1e-5f);
}

TEST(DemoCameraController, PanMovesThePointAtThePivotWithTheCursor) {
    for (const Camera& start : {paperCamera(), plainCamera()}) {
        CameraController controller(start, 2.0f);
        const CameraBasis basis = cameraBasis(start);
        controller.pan({100.0f, 0.0f}, 200.0f); // half the view's height to the right
        EXPECT_EQ(controller.camera().forward, start.forward);
        // The view is 2 * tan(45 deg) / focal length high at unit distance: 100 of 200 pixels at
        // distance 2 is 2 / focal length (the paper's |F|, or 1).
        const glm::vec3 moved = controller.camera().position - start.position;
        expectNear(moved, -basis.right * (2.0f / start.focalLength));
    }
}

TEST(DemoCameraController, FlyMovesInPivotDistancesPerSecond) {
    const Camera start = paperCamera();
    CameraController controller(start, 2.0f);
    controller.fly({0.0f, 0.0f, 1.0f}, 0.5f);
    expectNear(controller.camera().position, start.position + glm::normalize(start.forward) * 1.0f);
    controller.fly({0.0f, 1.0f, 0.0f}, 1.0f);
    expectNear(controller.camera().position, start.position + glm::normalize(start.forward) + glm::vec3(0.0f, 2.0f, 0.0f));
}

// V prints the camera as sceneToJson writes it: the paper's close camera untouched, and a moved
// one under a name of its own; either line, pasted into a scene file, gives the camera back.
TEST(DemoCameraLine, IsTheSceneFileCameraLine) {
    const CameraController untouched(paperCamera(), 2.0f);
    EXPECT_EQ(sceneCameraLine(untouched),
              "{\"name\": \"close\", \"position\": [0.9, 0.8, 2], \"forward\": [-0.35, -0.2, -1], \"up\": [0, 1, 0], "
              "\"fov_y\": 90, \"focal_length\": 1.078193, \"mirrored\": true}");
    CameraController moved(plainCamera(), 2.0f);
    moved.fly({0.0f, 0.0f, 1.0f}, 0.25f);
    const std::string line = sceneCameraLine(moved);
    EXPECT_TRUE(line.starts_with("{\"name\": \"plain_free\", \"position\": [")) << line;
    EXPECT_TRUE(line.ends_with(", \"up\": [0, 1, 0], \"fov_y\": 90, \"focal_length\": 1, \"mirrored\": false}")) << line;
    EXPECT_EQ(line.find('\n'), std::string::npos);
    for (const CameraController* controller : {&untouched, static_cast<const CameraController*>(&moved)}) {
        const std::string text = "{\"cameras\": [" + sceneCameraLine(*controller) + "], \"objects\": [{\"type\": \"sphere\", \"params\": [1]}]}";
        const Camera back = parseScene(text, "pasted.json").cameras.at(0);
        const Camera& c = controller->camera();
        EXPECT_EQ(back.position, c.position);
        EXPECT_EQ(back.forward, c.forward);
        EXPECT_EQ(back.up, c.up);
        EXPECT_EQ(back.fovYDegrees, c.fovYDegrees);
        EXPECT_EQ(back.focalLength, c.focalLength);
        EXPECT_EQ(back.mirrored, c.mirrored);
    }
}

TEST(DemoCameraController, DefaultPivotIsTheObjectsCentroidAhead) {
    Scene scene;
    scene.objects.resize(2);
    scene.objects[0].position = {0.0f, 0.0f, -4.0f};
    scene.objects[1].position = {0.0f, 0.0f, -6.0f};
    const Camera camera{.name = "c", .position = {0.0f, 0.0f, 0.0f}, .forward = {0.0f, 0.0f, -2.0f}};
    EXPECT_NEAR(defaultPivotDistance(scene, camera), 5.0f, 1e-5f);
    const Camera behind{.name = "b", .position = {0.0f, 0.0f, -10.0f}, .forward = {0.0f, 0.0f, -1.0f}};
    EXPECT_NEAR(defaultPivotDistance(scene, behind), 5.0f, 1e-5f); // behind: its distance
}

TEST(DemoFileWatch, SeesEachChangeOnceAndNothingElse) {
    const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "hart_demo_file_watch";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / "scene.json";
    std::ofstream(file) << "{}";
    using namespace std::chrono_literals;
    FileWatch watch(file, 250ms);
    auto now = FileWatch::Clock::now();
    EXPECT_FALSE(watch.changed(now + 1s)); // unchanged
    std::ofstream(file) << "{\"changed\": true}";
    EXPECT_FALSE(watch.changed(now + 1100ms)); // changed, but looked at less than an interval ago
    EXPECT_TRUE(watch.changed(now + 2s));
    EXPECT_FALSE(watch.changed(now + 3s));
    std::filesystem::remove(file);
    EXPECT_TRUE(watch.changed(now + 4s)); // gone
    EXPECT_FALSE(watch.changed(now + 5s));
    std::ofstream(file) << "{}";
    EXPECT_TRUE(watch.changed(now + 6s)); // back
    std::filesystem::remove_all(dir);
}

TEST(OptionTables, OfferEveryKindAndNoBruteForceTraversal) {
    EXPECT_EQ(offeredValues<BoundKind>(), (std::vector<BoundKind>{BoundKind::None, BoundKind::Sphere, BoundKind::Box}));
    EXPECT_EQ(offeredValues<BvhKind>(), (std::vector<BvhKind>{BvhKind::None, BvhKind::Sphere, BvhKind::Box}));
    const std::vector<Traversal> traversals = offeredValues<Traversal>();
    EXPECT_EQ(std::count(traversals.begin(), traversals.end(), Traversal::Linear), 0); // brute force is "BVH none"
    for (const Traversal t : {Traversal::Paper, Traversal::Pruned, Traversal::Nearest, Traversal::Ray}) {
        EXPECT_EQ(std::count(traversals.begin(), traversals.end(), t), 1) << optionName(t);
        EXPECT_EQ(parseOption<Traversal>(optionName(t), "--bvh-traversal"), t);
    }
}

TEST(DemoSettings, OnlyBoundsAndBvhChangesNeedPreparing) {
    const AccelerationOptions base;
    AccelerationOptions traversal = base;
    traversal.traversal = Traversal::Nearest;
    traversal.boundThreshold = 0.01f; // read by the renderer every frame
    EXPECT_FALSE(needsPrepare(base, traversal));
    AccelerationOptions bounds = base;
    bounds.bounds = BoundKind::Box;
    EXPECT_TRUE(needsPrepare(base, bounds));
    AccelerationOptions bvh = base;
    bvh.bvh = BvhKind::Sphere;
    EXPECT_TRUE(needsPrepare(base, bvh));
    AccelerationOptions culled = base;
    culled.traversal = Traversal::Ray; // needs every object's bounds
    EXPECT_TRUE(needsPrepare(base, culled));
}

TEST(DemoSettings, HeatmapIsTheCountingVariantAndBruteForceIgnoresTheTraversal) {
    const TraceVariant heat = traceVariant(DemoShading::Evaluations, Traversal::Pruned, true);
    EXPECT_TRUE(heat.recordCost);
    EXPECT_EQ(heat.traversal, Traversal::Pruned);
    const TraceVariant lit = traceVariant(DemoShading::Lit, Traversal::Pruned, false);
    EXPECT_FALSE(lit.recordCost);
    EXPECT_EQ(lit.shading, Shading::Lit);
    EXPECT_EQ(lit.traversal, Traversal::Linear);
    EXPECT_EQ(traceVariant(DemoShading::Lit, Traversal::Ray, false).traversal, Traversal::Ray);
    EXPECT_EQ(traceVariant(DemoShading::Lit, Traversal::Ray, false, TracePath::Compute).path, TracePath::Compute);
    for (const DemoShading s : offeredValues<DemoShading>()) EXPECT_EQ(parseOption<DemoShading>(optionName(s), "--shading"), s);
    EXPECT_THROW(parseOption<DemoShading>("blob", "--shading"), std::runtime_error);
}

// The builder's worker prepares off the caller's thread; its outcome, within a minute.
SceneUpdate waitForUpdate(SceneBuilder& builder) {
    for (int i = 0; i < 600; ++i) {
        if (std::optional<SceneUpdate> update = builder.takeUpdate()) return std::move(*update);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "the scene builder did not finish within a minute";
    return {};
}

SceneBuilder builderFor(const std::filesystem::path& file, const Scene& scene) {
    return SceneBuilder(file, scene, AccelerationOptions{}, GpuContextOptions{}, CalibrationShot{scene.cameras.front(), 64, 64});
}

// The overlay's motion slider: a new amplitude prepares the scene again with each group's bound
// grown by it, and 0 gives the still scene's bounds back.
TEST(DemoSceneBuilder, ANewMotionAmplitudePreparesTheGroupsForItsReach) {
    const std::filesystem::path file = std::filesystem::path(HART_TEST_DATA_DIR) / "scenes/good/csg.json";
    const Scene scene = loadScene(file);
    const auto group = std::find_if(scene.objects.begin(), scene.objects.end(), [](const SceneObject& o) { return o.isGroup(); });
    ASSERT_NE(group, scene.objects.end());
    const std::size_t g = static_cast<std::size_t>(group - scene.objects.begin());
    SceneBuilder builder = builderFor(file, scene);

    builder.setMotion(0.05);
    SceneUpdate moving = waitForUpdate(builder);
    ASSERT_TRUE(moving.error.empty()) << moving.error;
    ASSERT_TRUE(moving.prepared);
    EXPECT_EQ(moving.prepared->scene.motion.amplitude, 0.05f);
    EXPECT_FALSE(moving.reloaded);

    builder.setMotion(0.0);
    SceneUpdate still = waitForUpdate(builder);
    ASSERT_TRUE(still.error.empty()) << still.error;
    ASSERT_TRUE(still.prepared);
    EXPECT_FALSE(still.prepared->scene.motion.moves());
    const ObjectBound& grown = moving.prepared->bounds[g];
    const ObjectBound& tight = still.prepared->bounds[g];
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LT(grown.boxMin[axis], tight.boxMin[axis]) << "axis " << axis;
        EXPECT_GT(grown.boxMax[axis], tight.boxMax[axis]) << "axis " << axis;
    }
    EXPECT_GT(grown.sphereRadius, tight.sphereRadius);

    builder.setMotion(0.0); // the amplitude it has: nothing to prepare
    const SceneUpdate same = waitForUpdate(builder);
    EXPECT_TRUE(same.error.empty()) << same.error;
    EXPECT_FALSE(same.prepared);
}

// A scene without groups has nothing to move: --motion's one line, and nothing new is shown.
TEST(DemoSceneBuilder, MotionOfASceneWithoutGroupsIsRefused) {
    const std::filesystem::path file = std::filesystem::path(HART_TEST_DATA_DIR) / "scenes/good/minimal.json";
    const Scene scene = loadScene(file);
    SceneBuilder builder = builderFor(file, scene);
    builder.setMotion(0.05);
    const SceneUpdate update = waitForUpdate(builder);
    EXPECT_FALSE(update.prepared);
    EXPECT_NE(update.error.find("--motion"), std::string::npos) << update.error;
    EXPECT_NE(update.error.find("minimal.json has none"), std::string::npos) << update.error;
}

} // namespace
} // namespace hart
