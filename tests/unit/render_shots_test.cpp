// Sequences: the orbit's cameras (render/camera_orbit.h) and the images hart render names for
// --camera all and --orbit (cli/render_shots.h).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "cli/render_shots.h"
#include "render/camera_orbit.h"
#include "util/command_line.h"

namespace hart {
namespace {

Scene twoCameraScene() {
    Scene scene;
    scene.name = "demo scene";
    scene.cameras = {{.name = "front", .position = {0, 1, 5}, .forward = {0, 0, -1}}, {.name = "top view", .position = {0, 5, 0}, .forward = {0, -1, 0}, .up = {0, 0, -1}}};
    SceneObject a;
    a.type = PrimitiveType::Sphere;
    a.params = {1.0f};
    a.position = {2, 0, 0};
    SceneObject b = a;
    b.position = {4, 0, 0};
    scene.objects = {a, b};
    return scene;
}

void expectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-4f);
    EXPECT_NEAR(a.y, b.y, 1e-4f);
    EXPECT_NEAR(a.z, b.z, 1e-4f);
}

TEST(CameraOrbit, CentreIsTheMiddleOfEveryObjectsBox) { expectNear(sceneBoundsCentre(twoCameraScene()), {3, 0, 0}); }

TEST(CameraOrbit, FramesCircleTheCentreCounterClockwiseFromAboveLookingAtIt) {
    const Camera start{.name = "cam", .position = {0, 2, 4}, .forward = {0, 0, -1}, .fovYDegrees = 40.0f, .focalLength = 2.0f, .mirrored = true};
    const std::vector<Camera> frames = orbitCameras(start, {0, 1, 0}, 4);
    ASSERT_EQ(frames.size(), 4u);
    expectNear(frames[0].position, start.position);
    expectNear(frames[1].position, {4, 2, 0}); // +z turned 90 degrees about +y is +x
    expectNear(frames[2].position, {0, 2, -4});
    expectNear(frames[3].position, {-4, 2, 0});
    for (const Camera& c : frames) {
        expectNear(glm::normalize(c.forward), glm::normalize(glm::vec3(0, 1, 0) - c.position));
        EXPECT_EQ(c.fovYDegrees, 40.0f);
        EXPECT_EQ(c.focalLength, 2.0f);
        EXPECT_TRUE(c.mirrored);
    }
    EXPECT_EQ(frames[3].name, "cam_orbit_3");
}

TEST(CameraOrbit, ACameraOnTheAxisTurnsInPlace) {
    const Camera start{.name = "top", .position = {0, 5, 0}, .forward = {1, -1, 0}};
    const std::vector<Camera> frames = orbitCameras(start, {0, 0, 0}, 4);
    expectNear(frames[1].position, start.position);
    expectNear(frames[1].forward, {0, -1, -1}); // +x turned 90 degrees about +y is -z
}

TEST(RenderShots, OneCameraIsOneImageNamedAsBefore) {
    const Scene scene = twoCameraScene();
    const std::vector<RenderShot> shots = planShots({.camera = "", .orbit = 0, .out = "", .scenePath = "s.json"}, scene);
    ASSERT_EQ(shots.size(), 1u);
    EXPECT_EQ(shots[0].image, "demo_scene_front.png");
    EXPECT_EQ(planShots({.camera = "top view", .orbit = 0, .out = "x/y.png", .scenePath = "s.json"}, scene)[0].image, "x/y.png");
}

TEST(RenderShots, EveryCameraGetsItsOwnImage) {
    const Scene scene = twoCameraScene();
    const std::vector<RenderShot> shots = planShots({.camera = "all", .orbit = 0, .out = "", .scenePath = "s.json"}, scene);
    ASSERT_EQ(shots.size(), 2u);
    EXPECT_EQ(shots[0].image, "demo_scene_front.png");
    EXPECT_EQ(shots[1].image, "demo_scene_top_view.png");
    EXPECT_EQ(shots[1].camera.name, "top view");
    EXPECT_EQ(planShots({.camera = "all", .orbit = 0, .out = "shots/a.png", .scenePath = "s.json"}, scene)[1].image, "shots/a_top_view.png");
}

TEST(RenderShots, AnOrbitIsNumberedFromTheChosenCamera) {
    const Scene scene = twoCameraScene();
    const std::vector<RenderShot> shots = planShots({.camera = "front", .orbit = 3, .out = "", .scenePath = "s.json"}, scene);
    ASSERT_EQ(shots.size(), 3u);
    EXPECT_EQ(shots[0].image, "demo_scene_front_orbit_0000.png");
    EXPECT_EQ(shots[2].image, "demo_scene_front_orbit_0002.png");
    expectNear(shots[0].camera.position, scene.cameras[0].position);
    const std::vector<RenderShot> many = planShots({.camera = "", .orbit = 12345, .out = "v/f.png", .scenePath = "s.json"}, scene);
    EXPECT_EQ(many.back().image, "v/f_12344.png"); // as many digits as the last number needs
    EXPECT_EQ(many.front().image, "v/f_00000.png");
}

TEST(RenderShots, RefusesWhatCannotBeWrittenApart) {
    Scene scene = twoCameraScene();
    EXPECT_THROW(planShots({.camera = "all", .orbit = 4, .out = "", .scenePath = "s.json"}, scene), UsageError);
    EXPECT_THROW(planShots({.camera = "side", .orbit = 4, .out = "", .scenePath = "s.json"}, scene), UsageError);
    scene.cameras[1].name = "front "; // "front_" and "front" differ; make them collide
    scene.cameras[0].name = "front?";
    try {
        planShots({.camera = "all", .orbit = 0, .out = "", .scenePath = "s.json"}, scene);
        FAIL() << "two cameras writing one file were accepted";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--camera all: two cameras would both write demo_scene_front_.png (rename one in s.json)");
    }
}

} // namespace
} // namespace hart
