// hart-scenegen's scenes and the primitive extents they rely on. Expected values come from the
// issue text and from hand derivations, not from the generator's output.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/object_transform.h"
#include "scenegen/paper_scenes.h"
#include "scene/primitive_extent.h"
#include "render/camera.h"
#include "scenegen/random_scene.h"
#include "scene/scene_json.h"
#include "temporary_directory.h"

namespace hart {
namespace {

using Layout = RandomSceneOptions::Layout;
constexpr Layout kLayouts[] = {Layout::Grid, Layout::Uniform, Layout::Clustered, Layout::Wall};
constexpr float kTolerance = 1e-5f;

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = kTolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void expectObject(const SceneObject& object, PrimitiveType type, const std::vector<float>& params,
                  const glm::vec3& position, const glm::vec3& color) {
    EXPECT_EQ(object.type, type);
    EXPECT_EQ(object.params, params);
    EXPECT_EQ(object.position, position);
    EXPECT_EQ(object.color, color);
    EXPECT_EQ(object.rotationDegrees, glm::vec3(0.0f));   // the paper's objects are translated only
    EXPECT_EQ(object.scale, 1.0f);
}

const Scene& paperScene(const std::vector<Scene>& scenes, std::string_view name) {
    const Scene* scene = findPaperScene(scenes, name);
    if (scene == nullptr) throw std::runtime_error("no paper scene " + std::string(name));
    return *scene;
}

const glm::vec3 kRed{1, 0, 0}, kGreen{0, 1, 0}, kBlue{0, 0, 1}, kYellow{1, 1, 0}, kMagenta{1, 0, 1}, kCyan{0, 1, 1};

// ---- primitive extents ----

TEST(PrimitiveExtent, SphereBoxAndOctahedronAreTheirSizes) {
    const Aabb sphere = primitiveObjectAabb(PrimitiveType::Sphere, std::vector<float>{2.0f});
    expectVec3Near(sphere.min, {-2, -2, -2});
    expectVec3Near(sphere.max, {2, 2, 2});
    EXPECT_FLOAT_EQ(primitiveBoundingRadius(PrimitiveType::Sphere, std::vector<float>{2.0f}), 2.0f);
    EXPECT_FLOAT_EQ(primitiveBoundingRadius(PrimitiveType::Box, std::vector<float>{1, 2, 2}), 3.0f);
    EXPECT_FLOAT_EQ(primitiveBoundingRadius(PrimitiveType::Octahedron, std::vector<float>{1.3f}), 1.3f);
}

TEST(PrimitiveExtent, LinkIsATorusStretchedAlongY) {
    const std::vector<float> link{0.8f, 0.8f, 0.2f};   // le, r1, r2 of the paper's link
    const Aabb box = primitiveObjectAabb(PrimitiveType::Link, link);
    expectVec3Near(box.max, {1.0f, 1.8f, 0.2f});
    expectVec3Near(box.min, {-1.0f, -1.8f, -0.2f});
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::Link, link), 1.8f, kTolerance);   // (0, le + r1 + r2, 0)
}

TEST(PrimitiveExtent, HexPrismHasFlatsOnYAndVerticesOnX) {
    const std::vector<float> prism{0.8f, 0.5f};
    const Aabb box = primitiveObjectAabb(PrimitiveType::HexPrism, prism);
    expectVec3Near(box.max, {0.92376043f, 0.8f, 0.5f});   // 0.8 * 2 / sqrt(3)
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::HexPrism, prism), 1.0503967f, kTolerance);   // sqrt(0.8533 + 0.25)
}

TEST(PrimitiveExtent, ConeHangsBelowItsApex) {
    const std::vector<float> cone{45.0f, 2.0f};
    const Aabb box = primitiveObjectAabb(PrimitiveType::Cone, cone);
    expectVec3Near(box.min, {-2, -2, -2});
    expectVec3Near(box.max, {2, 0, 2});
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::Cone, cone), 2.0f * std::sqrt(2.0f), kTolerance);
}

TEST(PrimitiveExtent, CapsuleRisesFromTheOrigin) {
    const std::vector<float> capsule{1.0f, 0.5f};
    const Aabb box = primitiveObjectAabb(PrimitiveType::Capsule, capsule);
    expectVec3Near(box.min, {-0.5f, -0.5f, -0.5f});
    expectVec3Near(box.max, {0.5f, 1.5f, 0.5f});
    EXPECT_FLOAT_EQ(primitiveBoundingRadius(PrimitiveType::Capsule, capsule), 1.5f);
}

TEST(PrimitiveExtent, PyramidStandsOnAUnitBase) {
    const Aabb box = primitiveObjectAabb(PrimitiveType::Pyramid, std::vector<float>{4.0f});
    expectVec3Near(box.min, {-0.5f, 0.0f, -0.5f});
    expectVec3Near(box.max, {0.5f, 4.0f, 0.5f});
    EXPECT_FLOAT_EQ(primitiveBoundingRadius(PrimitiveType::Pyramid, std::vector<float>{4.0f}), 4.0f);   // apex
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::Pyramid, std::vector<float>{0.5f}), 0.70710678f, kTolerance);   // base corner
}

TEST(PrimitiveExtent, RoundedShapesReachTheirOuterBounds) {
    const std::vector<float> roundBox{1, 2, 3, 0.5f};
    expectVec3Near(primitiveObjectAabb(PrimitiveType::RoundBox, roundBox).max, {1, 2, 3});
    // Corner of the inner box (0.5, 1.5, 2.5), plus the rounding radius.
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::RoundBox, roundBox), 3.4580399f, kTolerance);
    expectVec3Near(primitiveObjectAabb(PrimitiveType::Torus, std::vector<float>{1.0f, 0.25f}).max, {1.25f, 0.25f, 1.25f});
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::CappedCylinder, std::vector<float>{0.6f, 0.8f}), 1.0f, kTolerance);
    const std::vector<float> frame{0.9f, 0.9f, 1.0f, 0.1f};
    expectVec3Near(primitiveObjectAabb(PrimitiveType::BoxFrame, frame).max, {0.9f, 0.9f, 1.0f});
    EXPECT_NEAR(primitiveBoundingRadius(PrimitiveType::BoxFrame, frame), 1.6186414f, kTolerance);   // sqrt(2.62)
}

TEST(PrimitiveExtent, MandelbulbBoundHoldsTheEscapeRadius) {
    const float escapeRadius = std::pow(2.0f, 1.0f / 7.0f);   // beyond it power-8 orbits diverge
    const Aabb box = primitiveObjectAabb(PrimitiveType::Mandelbulb, {});
    EXPECT_GE(box.max.x, escapeRadius);
    EXPECT_LE(box.min.y, -escapeRadius);
    EXPECT_GE(primitiveBoundingRadius(PrimitiveType::Mandelbulb, {}), escapeRadius);
}

TEST(PrimitiveExtent, WrongParameterCountIsRefused) {
    EXPECT_THROW(primitiveObjectAabb(PrimitiveType::Box, std::vector<float>{1, 2}), std::invalid_argument);
    EXPECT_THROW(primitiveBoundingRadius(PrimitiveType::Sphere, {}), std::invalid_argument);
}

TEST(ObjectTransform, PositiveZRotationTurnsXTowardsY) {
    expectVec3Near(objectRotation({0, 0, 90}) * glm::vec3(1, 0, 0), {0, 1, 0});
    expectVec3Near(objectRotation({90, 0, 0}) * glm::vec3(0, 1, 0), {0, 0, 1});
    expectVec3Near(objectRotation({0, 90, 0}) * glm::vec3(0, 0, 1), {1, 0, 0});
}

SceneObject box(glm::vec3 half, glm::vec3 rotationDegrees = {0, 0, 0}) {
    return {.type = PrimitiveType::Box, .params = {half.x, half.y, half.z}, .position = {0, 0, 0},
            .rotationDegrees = rotationDegrees, .scale = 1.0f, .color = {1, 1, 1}};
}

TEST(WorldAabb, QuarterTurnAboutZSwapsXAndY) {
    const Aabb world = worldAabb(box({1, 2, 3}, {0, 0, 90}));
    expectVec3Near(world.max, {2, 1, 3});
    expectVec3Near(world.min, {-2, -1, -3});
}

TEST(WorldAabb, XTurnsBeforeY) {
    // X first: (1, 2, 3) -> (1, 3, 2), then Y: -> (2, 3, 1). Y first would give (3, 1, 2).
    expectVec3Near(worldAabb(box({1, 2, 3}, {90, 90, 0})).max, {2, 3, 1});
}

TEST(WorldAabb, EighthTurnGrowsTheBox) {
    expectVec3Near(worldAabb(box({1, 1, 1}, {0, 0, 45})).max, {std::sqrt(2.0f), std::sqrt(2.0f), 1.0f});
}

TEST(WorldAabb, ScalesThenTranslates) {
    SceneObject object = box({1, 2, 3});
    object.scale = 2.0f;
    object.position = {10, 0, -5};
    const Aabb world = worldAabb(object);
    expectVec3Near(world.min, {8, -4, -11});
    expectVec3Near(world.max, {12, 4, 1});
}

TEST(WorldAabb, OffCentreBoxesRotateAboutTheObjectOrigin) {
    SceneObject capsule{.type = PrimitiveType::Capsule, .params = {1.0f, 0.5f}, .position = {0, 1, 0},
                        .rotationDegrees = {180, 0, 0}, .scale = 1.0f, .color = {1, 1, 1}};
    const Aabb world = worldAabb(capsule);   // upside down: the segment now runs from y = 1 to y = 0
    expectVec3Near(world.min, {-0.5f, -0.5f, -0.5f});
    expectVec3Near(world.max, {0.5f, 1.5f, 0.5f});
}

// ---- the paper's scenes ----

TEST(PaperScenes, AreTheNineOfTheIssueInOrder) {
    std::vector<std::string> names;
    for (const Scene& scene : paperScenes()) names.push_back(scene.name);
    EXPECT_EQ(names, (std::vector<std::string>{"link", "octahedron", "box_frame", "hex_prism", "pyramid", "mandelbulb",
                                               "low", "medium", "high"}));
}

TEST(PaperScenes, ShareThePapersImageMarchAndBackground) {
    for (const Scene& scene : paperScenes()) {
        SCOPED_TRACE(scene.name);
        EXPECT_EQ(scene.width, 600u);
        EXPECT_EQ(scene.height, 600u);
        EXPECT_EQ(scene.march.hitEpsilon, 0.001f);
        EXPECT_EQ(scene.march.maxDistance, 1000.0f);
        EXPECT_EQ(scene.march.maxSteps, 100000u);
        EXPECT_EQ(scene.background, glm::vec3(1, 1, 1));
        ASSERT_EQ(scene.cameras.size(), 2u);
        EXPECT_EQ(scene.cameras[0].name, "close");
        EXPECT_EQ(scene.cameras[1].name, "normal");
        for (const Camera& camera : scene.cameras) {
            EXPECT_EQ(camera.forward, glm::vec3(-0.35f, -0.2f, -1.0f));
            EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
            EXPECT_EQ(camera.fovYDegrees, 90.0f);
            // The paper's F's length is its focal length, as the float the renderer computes: the
            // device gets F itself (render/camera.cpp), and the paper's mirrored basis.
            EXPECT_EQ(camera.focalLength, glm::length(camera.forward));
            EXPECT_TRUE(camera.mirrored);
        }
    }
}

TEST(PaperScenes, CamerasSitAtTheIssuesOrigins) {
    const glm::vec3 k0{0.9f, 0.8f, 2.0f}, k1{1.95f, 1.4f, 5.0f}, k2{3, 2, 8}, k3{4.05f, 2.6f, 11.0f};
    const std::map<std::string, std::pair<glm::vec3, glm::vec3>> expected{
        {"link", {k0, k1}}, {"octahedron", {k0, k1}}, {"box_frame", {k0, k1}}, {"hex_prism", {k0, k1}},
        {"pyramid", {k0, k1}}, {"mandelbulb", {k0, k1}}, {"low", {k1, k2}}, {"medium", {k1, k2}}, {"high", {k2, k3}}};
    for (const Scene& scene : paperScenes()) {
        SCOPED_TRACE(scene.name);
        EXPECT_EQ(scene.findCamera("close")->position, expected.at(scene.name).first);
        EXPECT_EQ(scene.findCamera("normal")->position, expected.at(scene.name).second);
    }
    // The literals agree with O_k = (3, 2, 8) + (2 - k) * 3 * F.
    const glm::vec3 f{-0.35f, -0.2f, -1.0f};
    expectVec3Near(k0, glm::vec3(3, 2, 8) + 6.0f * f);
    expectVec3Near(k3, glm::vec3(3, 2, 8) - 3.0f * f);
}

TEST(PaperScenes, SingleObjectScenesHoldTheIssuesShapes) {
    const std::vector<Scene> scenes = paperScenes();
    const glm::vec3 origin{0, 0, 0};
    const auto only = [&](std::string_view name) -> const SceneObject& {
        const Scene& scene = paperScene(scenes, name);
        EXPECT_EQ(scene.objects.size(), 1u) << name;
        return scene.objects.at(0);
    };
    expectObject(only("link"), PrimitiveType::Link, {0.8f, 0.8f, 0.2f}, origin, kRed);
    expectObject(only("octahedron"), PrimitiveType::Octahedron, {1.3f}, origin, kGreen);
    expectObject(only("box_frame"), PrimitiveType::BoxFrame, {0.9f, 0.9f, 1.0f, 0.1f}, origin, kBlue);
    expectObject(only("hex_prism"), PrimitiveType::HexPrism, {0.8f, 0.8f}, origin, kYellow);
    expectObject(only("pyramid"), PrimitiveType::Pyramid, {4.0f}, {0, -1.5f, 0}, kMagenta);
    expectObject(only("mandelbulb"), PrimitiveType::Mandelbulb, {}, origin, kBlue);
}

TEST(PaperScenes, LowHoldsTwoLinksAndTwoOctahedra) {
    const std::vector<Scene> scenes = paperScenes();
    const Scene& low = paperScene(scenes, "low");
    ASSERT_EQ(low.objects.size(), 4u);
    expectObject(low.objects[0], PrimitiveType::Link, {0.8f, 0.8f, 0.2f}, {0, 0, 1.5f}, kRed);
    expectObject(low.objects[1], PrimitiveType::Link, {0.5f, 0.5f, 0.13f}, {-1.5f, 1.5f, 0}, kRed);
    expectObject(low.objects[2], PrimitiveType::Octahedron, {1.0f}, {1.5f, 1.5f, 1.5f}, kGreen);
    expectObject(low.objects[3], PrimitiveType::Octahedron, {1.1f}, {-1.5f, -1.5f, 1.5f}, kGreen);
}

TEST(PaperScenes, MediumHoldsBoxFramesPrismsAndPyramids) {
    const std::vector<Scene> scenes = paperScenes();
    const Scene& medium = paperScene(scenes, "medium");
    ASSERT_EQ(medium.objects.size(), 10u);
    expectObject(medium.objects[0], PrimitiveType::BoxFrame, {0.7f, 0.7f, 0.7f, 0.05f}, {0, 1, 0}, kBlue);
    expectObject(medium.objects[1], PrimitiveType::BoxFrame, {0.6f, 0.6f, 0.6f, 0.04f}, {-2, -1, 2}, kBlue);
    expectObject(medium.objects[2], PrimitiveType::BoxFrame, {0.8f, 0.8f, 0.8f, 0.06f}, {2, -1, -2}, kBlue);
    expectObject(medium.objects[3], PrimitiveType::BoxFrame, {0.5f, 0.5f, 0.5f, 0.03f}, {-2, 2, -2}, kBlue);
    expectObject(medium.objects[4], PrimitiveType::HexPrism, {0.6f, 0.6f}, {2, -1, 2}, kYellow);
    expectObject(medium.objects[5], PrimitiveType::HexPrism, {0.8f, 0.8f}, {-2, 0, -1}, kYellow);
    expectObject(medium.objects[6], PrimitiveType::HexPrism, {0.5f, 0.5f}, {2, 1, -2}, kYellow);
    expectObject(medium.objects[7], PrimitiveType::Pyramid, {2.0f}, {0, -2, 0}, kMagenta);
    expectObject(medium.objects[8], PrimitiveType::Pyramid, {1.8f}, {2, 1, 1}, kMagenta);
    expectObject(medium.objects[9], PrimitiveType::Pyramid, {2.2f}, {-2, -2, -2}, kMagenta);
}

TEST(PaperScenes, HighHoldsTwelveColouredMandelbulbs) {
    const std::vector<Scene> scenes = paperScenes();
    const Scene& high = paperScene(scenes, "high");
    const std::vector<std::pair<glm::vec3, glm::vec3>> expected{
        {{0, 4, 0}, kCyan},     {{2, -2, 2}, kCyan},   {{0, -4, -2}, kYellow}, {{0, 0, 4}, kYellow},
        {{4, 0, 0}, kMagenta},  {{-4, 4, 2}, kMagenta}, {{4, 4, -4}, kRed},    {{-4, 0, -2}, kRed},
        {{-4, -4, 0}, kGreen},  {{-2, 0, -4}, kGreen}, {{2, -4, -4}, kBlue},   {{-2, -2, 4}, kBlue}};
    ASSERT_EQ(high.objects.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        SCOPED_TRACE(i);
        expectObject(high.objects[i], PrimitiveType::Mandelbulb, {}, expected[i].first, expected[i].second);
    }
}

TEST(PaperScenes, SurviveTheSceneFileRoundTrip) {
    for (const Scene& scene : paperScenes()) {
        SCOPED_TRACE(scene.name);
        const std::string json = sceneToJson(scene);
        const Scene parsed = parseScene(json, scene.name + ".json");
        EXPECT_EQ(parsed.name, scene.name);
        ASSERT_EQ(parsed.objects.size(), scene.objects.size());
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            expectObject(parsed.objects[i], scene.objects[i].type, scene.objects[i].params, scene.objects[i].position,
                         scene.objects[i].color);
        }
        EXPECT_EQ(parsed.findCamera("close")->position, scene.findCamera("close")->position);
        EXPECT_EQ(parsed.findCamera("normal")->forward, glm::vec3(-0.35f, -0.2f, -1.0f));
        EXPECT_EQ(sceneToJson(parsed), json);
    }
}

std::vector<std::string> entriesOf(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(PaperScenes, WriteAllNineThatLoadBack) {
    const TemporaryDirectory folder("paper_scenes_all_nine");
    const std::filesystem::path out = folder.path() / "new" / "paper";
    const std::vector<std::filesystem::path> written = writePaperScenes(out);
    const std::vector<Scene> scenes = paperScenes();
    ASSERT_EQ(written.size(), scenes.size());
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        EXPECT_EQ(written[i], out / (scenes[i].name + ".json"));
        EXPECT_EQ(loadScene(written[i]).objects.size(), scenes[i].objects.size());
    }
    EXPECT_EQ(entriesOf(out).size(), scenes.size()) << "no staging folder is left behind";
}

// The ninth target is a folder: before, the first eight were written and the ninth failed.
TEST(PaperScenes, WriteNothingWhenOneTargetCannotBeWritten) {
    const TemporaryDirectory folder("paper_scenes_ninth_fails");
    std::filesystem::create_directories(folder.path() / "high.json");
    saveScene(paperScenes().front(), folder.path() / "link.json"); // an earlier file stays as it was
    const std::string before = sceneToJson(loadScene(folder.path() / "link.json"));
    try {
        writePaperScenes(folder.path());
        ADD_FAILURE() << "wrote the paper scenes over a folder";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()), (folder.path() / "high.json").string() + ": is a directory, expected a file name");
    }
    EXPECT_EQ(entriesOf(folder.path()), (std::vector<std::string>{"high.json", "link.json"}));
    EXPECT_EQ(sceneToJson(loadScene(folder.path() / "link.json")), before);
}

// A failed write (here: the folder cannot hold the files because a file stands where it goes)
// leaves nothing behind either.
TEST(PaperScenes, WriteNothingWhenTheFolderCannotBeMade) {
    const TemporaryDirectory folder("paper_scenes_not_a_folder");
    saveScene(paperScenes().front(), folder.path() / "file");
    EXPECT_THROW(writePaperScenes(folder.path() / "file" / "out"), std::runtime_error);
    EXPECT_EQ(entriesOf(folder.path()), (std::vector<std::string>{"file"}));
}

// ---- random scenes ----

RandomSceneOptions options(std::size_t count, std::uint64_t seed, Layout layout, bool nonOverlapping = false) {
    return {.count = count, .seed = seed, .layout = layout, .nonOverlapping = nonOverlapping};
}

TEST(RandomScene, SameSeedGivesTheSameFile) {
    for (Layout layout : kLayouts) {
        for (bool apart : {false, true}) {
            SCOPED_TRACE(std::string(layoutName(layout)) + (apart ? " non-overlapping" : ""));
            EXPECT_EQ(sceneToJson(randomScene(options(500, 7, layout, apart))), sceneToJson(randomScene(options(500, 7, layout, apart))));
        }
    }
}

TEST(RandomScene, DifferentSeedsGiveDifferentScenes) {
    for (Layout layout : kLayouts) {
        SCOPED_TRACE(layoutName(layout));
        const Scene a = randomScene(options(200, 1, layout));
        const Scene b = randomScene(options(200, 2, layout));
        EXPECT_NE(a.name, b.name);
        EXPECT_NE(a.objects.front().params, b.objects.front().params);
        EXPECT_NE(a.objects.front().color, b.objects.front().color);
    }
}

TEST(RandomScene, NameSaysLayoutCountAndSeed) {
    EXPECT_EQ(randomScene(options(12, 34, Layout::Clustered)).name, "random_clustered_12_s34");
    EXPECT_EQ(randomScene(options(5, 6, Layout::Grid, true)).name, "random_grid_5_s6_nonoverlapping");
}

TEST(RandomScene, HonoursTheCountForEveryLayout) {
    for (Layout layout : kLayouts) {
        for (std::size_t count : {1u, 2u, 9u, 257u, 1000u}) {
            for (bool apart : {false, true}) {
                SCOPED_TRACE(std::string(layoutName(layout)) + " " + std::to_string(count));
                EXPECT_EQ(randomScene(options(count, 3, layout, apart)).objects.size(), count);
            }
        }
    }
}

TEST(RandomScene, RefusesCountsOutsideTheSceneLimit) {
    EXPECT_THROW(randomScene(options(0, 1, Layout::Uniform)), std::invalid_argument);
    EXPECT_THROW(randomScene(options(kMaxSceneObjects + 1, 1, Layout::Uniform)), std::invalid_argument);
}

TEST(RandomScene, MixesEveryPrimitiveButTheBevelBoxWithMandelbulbsRarest) {
    const Scene scene = randomScene(options(5000, 11, Layout::Uniform));
    std::map<PrimitiveType, std::size_t> counts;
    for (const SceneObject& object : scene.objects) ++counts[object.type];
    EXPECT_EQ(counts.size(), allPrimitives().size() - 1); // the bevel box would change every seeded scene
    EXPECT_EQ(counts.count(PrimitiveType::BevelBox), 0u);
    for (const auto& [type, count] : counts) {
        if (type != PrimitiveType::Mandelbulb) {
            EXPECT_GT(count, 2 * counts[PrimitiveType::Mandelbulb]) << primitiveInfo(type).name;
        }
    }
    std::set<float> scales;
    std::set<float> rotations;
    for (const SceneObject& object : scene.objects) {
        scales.insert(object.scale);
        rotations.insert(object.rotationDegrees.y);
    }
    EXPECT_GT(scales.size(), 100u);
    EXPECT_GT(rotations.size(), 1000u);
}

TEST(RandomScene, IsAValidSceneFile) {
    for (Layout layout : kLayouts) {
        SCOPED_TRACE(layoutName(layout));
        const std::string json = sceneToJson(randomScene(options(400, 5, layout, true)));
        EXPECT_EQ(sceneToJson(parseScene(json, "random.json")), json);   // parseScene validates every parameter
    }
}

bool overlaps(const Aabb& a, const Aabb& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y && a.min.z < b.max.z &&
           b.min.z < a.max.z;
}

TEST(RandomScene, NonOverlappingBoxesReallyAreDisjoint) {
    for (Layout layout : kLayouts) {
        SCOPED_TRACE(layoutName(layout));
        const Scene scene = randomScene(options(2000, 9, layout, true));
        std::vector<Aabb> boxes;
        for (const SceneObject& object : scene.objects) boxes.push_back(worldAabb(object));
        std::size_t overlapping = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            for (std::size_t j = i + 1; j < boxes.size(); ++j) overlapping += overlaps(boxes[i], boxes[j]) ? 1u : 0u;
        }
        EXPECT_EQ(overlapping, 0u);
    }
}

TEST(RandomScene, OverlappingIsAllowedWithoutTheOption) {
    // Clustered and unconstrained, 2000 objects of about unit size cannot all keep apart.
    const Scene scene = randomScene(options(2000, 9, Layout::Clustered));
    std::vector<Aabb> boxes;
    for (const SceneObject& object : scene.objects) boxes.push_back(worldAabb(object));
    std::size_t overlapping = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        for (std::size_t j = i + 1; j < boxes.size(); ++j) overlapping += overlaps(boxes[i], boxes[j]) ? 1u : 0u;
    }
    EXPECT_GT(overlapping, 0u);
}

// Whether p projects inside the camera's image (aspect 1).
bool inView(const Camera& camera, const glm::vec3& p) {
    const CameraBasis basis = cameraBasis(camera);
    const glm::vec3 v = p - camera.position;
    const float depth = glm::dot(v, glm::normalize(basis.forward));
    const float limit = tanHalfViewAngle(camera) * depth;
    return depth > 0.0f && std::abs(glm::dot(v, basis.right)) <= limit && std::abs(glm::dot(v, basis.up)) <= limit;
}

TEST(RandomScene, CamerasFrameEveryObject) {
    for (Layout layout : kLayouts) {
        for (std::size_t count : {1u, 50u, 3000u}) {
            SCOPED_TRACE(std::string(layoutName(layout)) + " " + std::to_string(count));
            const Scene scene = randomScene(options(count, 21, layout, count != 50));
            ASSERT_NE(scene.findCamera("main"), nullptr);
            ASSERT_NE(scene.findCamera("top"), nullptr);
            for (const Camera& camera : scene.cameras) {
                EXPECT_EQ(camera.fovYDegrees, 60.0f);
                EXPECT_EQ(camera.focalLength, 1.0f);
                EXPECT_EQ(glm::length(camera.forward), 1.0f) << "so that the device gets forward as written";
                EXPECT_TRUE(camera.mirrored) << "as every scaling run so far";
                std::size_t outside = 0;
                float farthest = 0.0f;
                for (const SceneObject& object : scene.objects) {
                    const Aabb box = worldAabb(object);
                    const glm::vec3 centre = 0.5f * (box.min + box.max);
                    outside += inView(camera, centre) ? 0u : 1u;
                    farthest = std::max(farthest, glm::length(box.max - camera.position));
                }
                EXPECT_EQ(outside, 0u) << camera.name;
                EXPECT_GT(scene.march.maxDistance, farthest) << camera.name;
            }
        }
    }
}

TEST(RandomScene, DensityStaysRoughlyConstantAsCountGrows) {
    const auto meanDistanceFromCentre = [](const Scene& scene) {
        double sum = 0.0;
        for (const SceneObject& object : scene.objects) sum += glm::length(object.position);
        return sum / static_cast<double>(scene.objects.size());
    };
    const double small = meanDistanceFromCentre(randomScene(options(1000, 4, Layout::Uniform)));
    const double large = meanDistanceFromCentre(randomScene(options(8000, 4, Layout::Uniform)));
    EXPECT_NEAR(large / small, 2.0, 0.1);   // eight times the objects in twice the width
}

// A wall keeps its depth and grows only in width (as the square root of the count), and its main
// camera looks at it face on: so every count fills the same part of the screen.
TEST(RandomScene, WallGrowsInWidthOnlyAndFacesItsCamera) {
    const auto extent = [](const Scene& scene) {
        glm::vec3 most(0.0f);
        for (const SceneObject& object : scene.objects) most = glm::max(most, glm::abs(object.position));
        return most;
    };
    const Scene small = randomScene(options(1000, 4, Layout::Wall));
    const Scene large = randomScene(options(16000, 4, Layout::Wall));
    EXPECT_LE(extent(small).z, 2.5f);
    EXPECT_LE(extent(large).z, 2.5f);
    EXPECT_NEAR(extent(large).x / extent(small).x, 4.0, 0.1);   // 16 times the objects, 4 times the width
    EXPECT_NEAR(extent(large).y / extent(small).y, 4.0, 0.1);
    const Camera& main = *large.findCamera("main");
    EXPECT_EQ(main.forward, glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(main.position.x, 0.0f);
    EXPECT_EQ(main.position.y, 0.0f);
    // Framed by its face: the nearest wall point is about 1.05 sqrt(3) half-widths away.
    EXPECT_NEAR(main.position.z / extent(large).x, 1.05 * std::sqrt(3.0), 0.1);
}

TEST(RandomScene, AMillionNonOverlappingObjectsGenerateQuickly) {
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = randomScene(options(1'000'000, 1, Layout::Uniform, true));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(scene.objects.size(), 1'000'000u);
    EXPECT_LT(seconds, 20.0);
    RecordProperty("generation_seconds", std::to_string(seconds));
}

} // namespace
} // namespace hart
