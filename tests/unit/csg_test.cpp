// CSG groups: the evaluator on the device (through the scene probe, the shaders' own code)
// against what the operators must give, the program's operand order, the host's group bounds,
// the evaluation-stack rule, the pruning grid against the whole tree, and the scene-file round
// trip of groups.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "accel/csg_program.h"
#include "accel/csg_pruning.h"
#include "accel/scene_gpu.h"
#include "render/scene_probe.h"
#include "render/scene_setup.h"
#include "scene/csg.h"
#include "scene/leaf_motion.h"
#include "scene/object_transform.h"
#include "scene/primitive_extent.h"
#include "scene/scene_json.h"

namespace hart {
namespace {

namespace fs = std::filesystem;
const fs::path kScenesDir = fs::path(HART_TEST_DATA_DIR) / "scenes";

SceneObject placed(SceneObject o, glm::vec3 position, glm::vec3 rotation, float scale) {
    o.position = position;
    o.rotationDegrees = rotation;
    o.scale = scale;
    return o;
}

SceneObject primitive(PrimitiveType type, std::vector<float> params, glm::vec3 position, glm::vec3 rotation = {}, float scale = 1.0f) {
    SceneObject o;
    o.type = type;
    o.params = std::move(params);
    return placed(std::move(o), position, rotation, scale);
}

SceneObject group(CsgOperator op, float blend, std::vector<SceneObject> children, glm::vec3 position = {}, glm::vec3 rotation = {},
                  float scale = 1.0f) {
    SceneObject g;
    g.type = PrimitiveType::Csg;
    g.csgOperator = op;
    g.blend = blend;
    g.children = std::move(children);
    return placed(std::move(g), position, rotation, scale);
}

Scene sceneOf(std::vector<SceneObject> objects) {
    Scene scene;
    scene.name = "csg";
    scene.cameras.push_back(Camera{.name = "main", .position = {0, 0, 5}});
    scene.objects = std::move(objects);
    return scene;
}

std::vector<glm::vec3> randomPoints(std::size_t count, glm::vec3 lo, glm::vec3 hi, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<glm::vec3> points(count);
    for (glm::vec3& p : points) {
        for (int k = 0; k < 3; ++k) p[k] = lo[k] + (hi[k] - lo[k]) * static_cast<float>(rng() >> 8) / 16777216.0f;
    }
    return points;
}

// Eight unit spheres at the origin under one smooth union of blend 0.4, as a scene file.
fs::path temporaryScene() {
    Scene scene = sceneOf({group(CsgOperator::Union, 0.4f, std::vector<SceneObject>(8, primitive(PrimitiveType::Sphere, {1.0f}, {})))});
    const fs::path path = fs::temp_directory_path() / "hart_csg_coincident.json";
    saveScene(scene, path);
    return path;
}

class CsgDeviceTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u); }

    // The scene's distance at every point, brute force: by default the whole tree (no pruning grid).
    std::vector<float> distances(const Scene& scene, std::span<const glm::vec3> points, CsgPruning pruning = CsgPruning::None) {
        return probeOf(scene, pruning)->distances(points, Traversal::Linear);
    }

    // A probe of the scene: one serves many queries (and a moving scene's times, SceneProbe::
    // moveLeaves), where each new one would prepare the scene and build its pipeline again.
    std::unique_ptr<SceneProbe> probeOf(const Scene& scene, CsgPruning pruning = CsgPruning::None) {
        AccelerationOptions options;
        options.csgPruning = pruning;
        const PreparedScene prepared = prepareScene(scene, options, gpu);
        return std::make_unique<SceneProbe>(gpu, prepared);
    }

    // Appends up to `count` points within rounding of the probed scene's surface: 20 bisections
    // (through a probe of the whole tree) of segments between consecutive points on either side of it.
    // Returns how many: none where the tree has no surface.
    std::size_t addSurfacePoints(SceneProbe& wholeTree, std::vector<glm::vec3>& points, std::size_t count) {
        const std::vector<float> d = wholeTree.distances(points, Traversal::Linear);
        std::vector<glm::vec3> inside, outside;
        for (std::size_t i = 0; i + 1 < points.size() && inside.size() < count; ++i) {
            if ((d[i] <= 0.0f) == (d[i + 1] <= 0.0f)) continue;
            inside.push_back(d[i] <= 0.0f ? points[i] : points[i + 1]);
            outside.push_back(d[i] <= 0.0f ? points[i + 1] : points[i]);
        }
        for (int step = 0; step < 20; ++step) {
            std::vector<glm::vec3> middle(inside.size());
            for (std::size_t i = 0; i < middle.size(); ++i) middle[i] = 0.5f * (inside[i] + outside[i]);
            const std::vector<float> m = wholeTree.distances(middle, Traversal::Linear);
            for (std::size_t i = 0; i < middle.size(); ++i) (m[i] <= 0.0f ? inside[i] : outside[i]) = middle[i];
        }
        points.insert(points.end(), outside.begin(), outside.end());
        return outside.size();
    }

    GpuContext gpu{GpuContextOptions{}};
};

// Three rotated, scaled primitives.
std::vector<SceneObject> threeShapes() {
    return {primitive(PrimitiveType::Sphere, {0.8f}, {-0.7f, 0.1f, 0.0f}),
            primitive(PrimitiveType::Box, {0.5f, 0.4f, 0.6f}, {0.5f, -0.2f, 0.3f}, {20, 40, 60}, 1.3f),
            primitive(PrimitiveType::Torus, {0.6f, 0.2f}, {0.1f, 0.6f, -0.4f}, {80, 0, 10}, 0.9f)};
}

TEST_F(CsgDeviceTest, HardOperatorsAreMinMaxAndMinusExactly) {
    const std::vector<SceneObject> shapes = threeShapes();
    const std::vector<glm::vec3> points = randomPoints(4096, glm::vec3(-2.5f), glm::vec3(2.5f), 1);
    std::vector<std::vector<float>> alone;
    for (const SceneObject& s : shapes) alone.push_back(distances(sceneOf({s}), points));
    const std::vector<float> unionOf = distances(sceneOf({group(CsgOperator::Union, 0.0f, shapes)}), points);
    const std::vector<float> interOf = distances(sceneOf({group(CsgOperator::Intersection, 0.0f, shapes)}), points);
    const std::vector<float> minus = distances(sceneOf({group(CsgOperator::Subtraction, 0.0f, shapes)}), points);
    // The top-level list is a hard union too: the same three as objects give the group's union.
    const std::vector<float> objects = distances(sceneOf(shapes), points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const float a = alone[0][i], b = alone[1][i], c = alone[2][i];
        ASSERT_EQ(unionOf[i], std::min({a, b, c})) << i;
        ASSERT_EQ(objects[i], unionOf[i]) << i;
        ASSERT_EQ(interOf[i], std::max({a, b, c})) << i;
        ASSERT_EQ(minus[i], std::max({a, -b, -c})) << i;
    }
}

// A subtraction whose right operand needs the larger stack is evaluated right first (the
// program swaps the pair back): the result must still be left minus right.
TEST_F(CsgDeviceTest, SwappedOperandsStillSubtractRightFromLeft) {
    const std::vector<SceneObject> shapes = threeShapes();
    const SceneObject right = group(CsgOperator::Union, 0.0f, {shapes[1], shapes[2]});
    const SceneObject minus = group(CsgOperator::Subtraction, 0.0f, {shapes[0], right});
    std::vector<gpu::GpuCsgNode> nodes;
    appendCsgProgram(minus, nodes);
    ASSERT_EQ(nodes.size(), 5u);
    EXPECT_EQ(nodes.back().info.w, 1u) << "the deeper right operand should go first";
    const std::vector<glm::vec3> points = randomPoints(4096, glm::vec3(-2.5f), glm::vec3(2.5f), 2);
    const std::vector<float> a = distances(sceneOf({shapes[0]}), points);
    const std::vector<float> b = distances(sceneOf({right}), points);
    const std::vector<float> d = distances(sceneOf({minus}), points);
    for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(d[i], std::max(a[i], -b[i])) << i;
}

// The quadratic smooth minimum: below the hard union by at most k/4, by exactly k/4 where the
// two distances are equal, and equal to it where they differ by k or more.
TEST_F(CsgDeviceTest, SmoothUnionFollowsTheQuadraticKernel) {
    const float k = 0.4f;
    const SceneObject left = primitive(PrimitiveType::Sphere, {0.7f}, {-0.6f, 0.0f, 0.0f});
    const SceneObject right = primitive(PrimitiveType::Sphere, {0.7f}, {0.6f, 0.0f, 0.0f});
    std::vector<glm::vec3> points = randomPoints(4096, glm::vec3(-2.0f), glm::vec3(2.0f), 3);
    for (glm::vec3& p : std::vector<glm::vec3>(points.begin(), points.begin() + 512)) points.push_back({0.0f, p.y, p.z}); // a = b
    const std::vector<float> a = distances(sceneOf({left}), points);
    const std::vector<float> b = distances(sceneOf({right}), points);
    const std::vector<float> smooth = distances(sceneOf({group(CsgOperator::Union, k, {left, right})}), points);
    std::size_t equalPairs = 0, farPairs = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const float hard = std::min(a[i], b[i]);
        ASSERT_LE(smooth[i], hard) << i;
        ASSERT_GE(smooth[i], hard - k / 4 - 1e-6f) << i;
        if (a[i] == b[i]) {
            ++equalPairs;
            ASSERT_NEAR(smooth[i], hard - k / 4, 1e-6f) << i;
        }
        if (std::abs(a[i] - b[i]) >= k) {
            ++farPairs;
            ASSERT_EQ(smooth[i], hard) << i;
        }
    }
    EXPECT_GE(equalPairs, 512u);
    EXPECT_GT(farPairs, 1000u);
}

// Nested groups with their own transforms: a group's position, rotation and scale move its
// children as one, and its blend radius scales with it.
TEST_F(CsgDeviceTest, GroupTransformsComposeLikeObjects) {
    const std::vector<SceneObject> shapes = threeShapes();
    const glm::vec3 position{0.3f, -0.2f, 0.5f}, rotation{10.0f, 70.0f, -30.0f};
    const float scale = 1.7f;
    const SceneObject inner = group(CsgOperator::Union, 0.1f, {shapes[0], shapes[1]});
    const SceneObject moved = group(CsgOperator::Union, 0.1f, {shapes[0], shapes[1]}, position, rotation, scale);
    // The moved group at p equals the unmoved one at the point p maps to in its frame, times scale.
    std::vector<glm::vec3> points = randomPoints(2048, glm::vec3(-3.0f), glm::vec3(3.0f), 4);
    const glm::mat3 toLocal = glm::transpose(objectRotation(rotation)) / scale;
    std::vector<glm::vec3> local;
    for (const glm::vec3& p : points) local.push_back(toLocal * (p - position));
    const std::vector<float> atLocal = distances(sceneOf({group(CsgOperator::Union, 0.0f, {inner})}), local);
    const std::vector<float> world = distances(sceneOf({group(CsgOperator::Union, 0.0f, {moved})}), points);
    for (std::size_t i = 0; i < points.size(); ++i) ASSERT_NEAR(world[i], scale * atLocal[i], 2e-5f * (1.0f + std::abs(world[i]))) << i;
}

// The host's group bound holds the surface: no point outside it (by more than rounding) has a
// distance of zero or less, for every group of the hand-written scene and LipschitzPruning's,
// and for eight coincident spheres under one smooth union, whose fold lies about 0.6 k below
// each (k/4 per fold would not hold it).
TEST_F(CsgDeviceTest, GroupBoundsHoldEverythingInside) {
    const fs::path coincident = temporaryScene();
    for (const fs::path& file : {kScenesDir / "good/csg.json", kScenesDir / "lp/test.json", kScenesDir / "lp/trees.json",
                                kScenesDir / "lp/molecule.json", coincident}) {
        const Scene scene = loadScene(file);
        for (const SceneObject& object : scene.objects) {
            if (!object.isGroup()) continue;
            const Aabb box = worldAabb(object);
            const glm::vec3 size = box.max - box.min;
            const std::vector<glm::vec3> points = randomPoints(100000, box.min - 0.3f * size, box.max + 0.3f * size, 5);
            const std::vector<float> d = distances(sceneOf({object}), points);
            std::size_t inside = 0, escaped = 0;
            const float slack = 1e-4f * glm::length(size);
            for (std::size_t i = 0; i < points.size(); ++i) {
                const glm::vec3& p = points[i];
                const bool inBox = glm::all(glm::greaterThanEqual(p, box.min - slack)) && glm::all(glm::lessThanEqual(p, box.max + slack));
                if (d[i] <= 0.0f) {
                    ++inside;
                    if (!inBox) ++escaped;
                }
            }
            SCOPED_TRACE(file.string());
            EXPECT_GT(inside, 0u);
            EXPECT_EQ(escaped, 0u) << "points inside the group but outside its bound";
        }
    }
}

// A random tree: nested groups of every operator, hard and smooth, rotated and scaled, over
// spheres, boxes, tori, capsules and bevel boxes; depth levels below the top.
SceneObject randomTree(std::mt19937& rng, int depth) {
    const auto uniform = [&](float lo, float hi) { return lo + (hi - lo) * static_cast<float>(rng() >> 8) / 16777216.0f; };
    const auto position = [&] { return glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)); };
    const auto rotation = [&] { return glm::vec3(uniform(0, 360), uniform(0, 360), uniform(0, 360)); };
    std::vector<SceneObject> children;
    const int count = 2 + static_cast<int>(rng() % 5);
    for (int i = 0; i < count; ++i) {
        if (depth > 0 && rng() % 3 == 0) {
            children.push_back(randomTree(rng, depth - 1));
            continue;
        }
        switch (rng() % 5) {
        case 0: children.push_back(primitive(PrimitiveType::Sphere, {uniform(0.1f, 0.5f)}, position())); break;
        case 1: children.push_back(primitive(PrimitiveType::Box, {uniform(0.1f, 0.4f), uniform(0.1f, 0.4f), uniform(0.1f, 0.4f)}, position(), rotation(), uniform(0.6f, 1.5f))); break;
        case 2: children.push_back(primitive(PrimitiveType::Torus, {uniform(0.2f, 0.4f), uniform(0.05f, 0.15f)}, position(), rotation())); break;
        case 3: children.push_back(primitive(PrimitiveType::Capsule, {uniform(0.2f, 0.6f), uniform(0.05f, 0.2f)}, position(), rotation())); break;
        default: children.push_back(primitive(PrimitiveType::BevelBox, {0.3f, 0.2f, 0.25f, 0.05f, 0.1f, 0.0f, 0.2f, 0.05f}, position(), rotation(), uniform(0.7f, 1.4f))); break;
        }
    }
    const CsgOperator op = std::array{CsgOperator::Union, CsgOperator::Union, CsgOperator::Intersection, CsgOperator::Subtraction}[rng() % 4];
    const float blend = rng() % 3 == 0 ? 0.0f : uniform(0.02f, 0.3f);
    return group(op, blend, std::move(children), position() * 0.3f, rotation(), uniform(0.8f, 1.3f));
}

// A tree of more blend radii than a grid has slots for (kCsgBlendSlots): a smooth union (k 0.1,
// applied 4 times) of spheres and of a smooth union (0.2, twice), an intersection (0.3), a
// subtraction (0.25) and a union (0.15), each applied once: the last two, applied as often as
// the intersection but later in the tree, keep their k in their records.
SceneObject manyBlendsTree() {
    const auto ball = [](float r, glm::vec3 at) { return primitive(PrimitiveType::Sphere, {r}, at); };
    return group(CsgOperator::Union, 0.1f,
                 {ball(0.3f, {-0.6f, 0, 0}), ball(0.25f, {0.6f, 0.1f, 0}),
                  group(CsgOperator::Union, 0.2f, {ball(0.2f, {0, 0.5f, 0}), ball(0.2f, {0.2f, 0.6f, 0.1f}), ball(0.15f, {-0.2f, 0.55f, 0})}),
                  group(CsgOperator::Intersection, 0.3f, {ball(0.35f, {0, -0.5f, 0}), primitive(PrimitiveType::Box, {0.3f, 0.2f, 0.3f}, {0.1f, -0.5f, 0})}),
                  group(CsgOperator::Subtraction, 0.25f, {ball(0.3f, {0, 0, 0.6f}), ball(0.15f, {0.15f, 0, 0.75f})}),
                  group(CsgOperator::Union, 0.15f, {ball(0.1f, {0, 0, -0.6f}), ball(0.12f, {0.1f, 0.05f, -0.65f})})});
}

// The scene files named, a scene of manyBlendsTree, then `randomTrees` scenes of one random tree
// each (from seed), every early out off: the probes evaluate each group's tree itself.
std::vector<std::pair<std::string, Scene>> pruningTestScenes(std::initializer_list<const char*> files, std::uint32_t seed, int randomTrees) {
    std::vector<std::pair<std::string, Scene>> scenes;
    for (const char* file : files) scenes.emplace_back(file, loadScene(kScenesDir / file));
    scenes.emplace_back("more blend radii than slots", sceneOf({manyBlendsTree()}));
    std::mt19937 rng(seed);
    for (int i = 0; i < randomTrees; ++i) {
        Scene random = sceneOf({});
        random.objects.push_back(randomTree(rng, 2));
        scenes.emplace_back("random tree " + std::to_string(i), random);
    }
    for (auto& [name, scene] : scenes) {
        for (SceneObject& object : scene.objects) object.bound = BoundKind::None;
    }
    return scenes;
}

// The pruning grid's programs equal the whole tree where a march can stop (|d| within twice the
// hit epsilon, where no cell is empty), and elsewhere give a distance no surface lies within:
// where the grid's is above the tree's (an empty cell's bound plus the way to its wall), points
// inside that ball are all outside the tree. At 10^5 points around each group of
// LipschitzPruning's scenes, the hand-written one and random trees, through the probes (the
// shaders' own lookup and evaluator), without early outs.
TEST_F(CsgDeviceTest, PruningGridEqualsTheWholeTreeWhereAMarchCanStop) {
    for (const auto& [name, scene] : pruningTestScenes({"good/csg.json", "lp/test.json", "lp/trees.json", "lp/molecule.json"}, 11, 4)) {
        SCOPED_TRACE(name);
        const float margin = 2.0f * scene.march.hitEpsilon;
        for (const SceneObject& object : scene.objects) {
            if (!object.isGroup()) continue;
            const Aabb box = worldAabb(object);
            const glm::vec3 size = box.max - box.min;
            std::vector<glm::vec3> points = randomPoints(100000, box.min - 0.2f * size, box.max + 0.2f * size, 7);
            Scene alone = scene;
            alone.objects = {object};
            const std::unique_ptr<SceneProbe> wholeTree = probeOf(alone);
            const std::size_t onSurface = addSurfacePoints(*wholeTree, points, 4000);
            const std::vector<float> whole = wholeTree->distances(points, Traversal::Linear);
            const std::vector<float> pruned = distances(alone, points, CsgPruning::Grid);
            std::size_t near = 0, differing = 0;
            std::vector<glm::vec3> inBalls; // points within the grid's distance of those where it is above the tree's
            for (std::size_t i = 0; i < points.size(); ++i) {
                const float rounding = 1e-5f * std::max(1.0f, std::abs(whole[i]));
                if (std::abs(whole[i]) < margin) {
                    ++near;
                    if (std::abs(pruned[i] - whole[i]) > rounding) ++differing;
                } else if (pruned[i] > whole[i] + rounding) {
                    for (const glm::vec3& u : randomPoints(4, glm::vec3(-1.0f), glm::vec3(1.0f), static_cast<std::uint32_t>(i))) {
                        if (glm::length(u) > 1e-3f) inBalls.push_back(points[i] + 0.999f * pruned[i] * glm::min(glm::length(u), 1.0f) * glm::normalize(u));
                    }
                }
            }
            EXPECT_GE(near, onSurface) << "the bisected points should all be near the surface";
            EXPECT_EQ(differing, 0u) << "pruned programs that differ from the tree near its surface";
            const std::vector<float> ballDistances = wholeTree->distances(inBalls, Traversal::Linear);
            const std::size_t reached = static_cast<std::size_t>(std::count_if(ballDistances.begin(), ballDistances.end(), [](float d) { return d <= 0.0f; }));
            EXPECT_EQ(reached, 0u) << "of " << inBalls.size() << " points within an empty cell's distance, some are inside the tree";
        }
    }
}

// Grids beyond the first 2^24 words (where a float no longer holds every index: the group's
// first word travels as the float's bits): three molecules side by side, 9.1 M words each, and
// the last one's grid, past 2^24, still equals its whole tree near its surface.
TEST_F(CsgDeviceTest, GridsPastTwoToTheTwentyFourWordsAreFound) {
    Scene scene = loadScene(kScenesDir / "lp" / "molecule.json");
    const SceneObject molecule = scene.objects.at(0);
    for (int copy = 1; copy < 3; ++copy) {
        scene.objects.push_back(molecule);
        scene.objects.back().position.x += 4.0f * static_cast<float>(copy);
    }
    const std::vector<ObjectBound> noBounds(scene.objects.size());
    const PackedScene packed = packObjects(scene, noBounds, CsgPruning::Grid);
    ASSERT_GE(std::bit_cast<std::uint32_t>(packed.objects[2].params0.z), 1u << 24);
    Scene last = scene;
    last.objects = {scene.objects[2]};
    last.objects[0].bound = BoundKind::None;
    const Aabb box = worldAabb(last.objects[0]);
    std::vector<glm::vec3> points = randomPoints(20000, box.min, box.max, 9);
    const std::unique_ptr<SceneProbe> wholeTree = probeOf(last);
    ASSERT_GT(addSurfacePoints(*wholeTree, points, 2000), 200u);
    for (SceneObject& object : scene.objects) object.bound = BoundKind::None;
    const std::vector<float> whole = wholeTree->distances(points, Traversal::Linear);
    const std::vector<float> pruned = distances(scene, points, CsgPruning::Grid);
    std::size_t near = 0, differing = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (std::abs(whole[i]) >= 2.0f * scene.march.hitEpsilon) continue;
        ++near;
        if (std::abs(pruned[i] - whole[i]) > 1e-5f * std::max(1.0f, std::abs(whole[i]))) ++differing;
    }
    EXPECT_GT(near, 200u);
    EXPECT_EQ(differing, 0u);
}

// A moving scene (SceneMotion): its group's bound and pruning grid are built once, for the
// motion's reach, and a frame only rewrites the leaves. At several times, with every leaf moved
// (on the device, as a frame moves them), the grid still equals the whole tree moved the same way
// where a march can stop, and no point inside the moved tree lies outside the bound.
TEST_F(CsgDeviceTest, BoundAndPruningGridHoldWhileTheLeavesMove) {
    for (const auto& [name, scene] : pruningTestScenes({"good/csg.json", "lp/trees.json"}, 23, 2)) {
        SCOPED_TRACE(name);
        const float margin = 2.0f * scene.march.hitEpsilon;
        for (const SceneObject& object : scene.objects) {
            if (!object.isGroup()) continue;
            const Aabb still = worldAabb(object);
            const glm::vec3 size = still.max - still.min;
            Scene alone = scene;
            alone.objects = {object};
            alone.motion.amplitude = 0.08f * std::max({size.x, size.y, size.z});
            const Aabb moving = transformedAabb(csgGroupAabb(object, alone.motion.amplitude / object.scale), object);
            // One grid for every time, as a moving scene's frames keep theirs.
            const std::unique_ptr<SceneProbe> wholeTree = probeOf(alone);
            const std::unique_ptr<SceneProbe> pruning = probeOf(alone, CsgPruning::Grid);
            for (const double seconds : {0.35, 1.2}) {
                SCOPED_TRACE(seconds);
                wholeTree->moveLeaves(seconds);
                pruning->moveLeaves(seconds);
                std::vector<glm::vec3> points = randomPoints(50000, still.min - 0.2f * size, still.max + 0.2f * size, 13);
                const std::size_t onSurface = addSurfacePoints(*wholeTree, points, 3000);
                const std::vector<float> whole = wholeTree->distances(points, Traversal::Linear);
                const std::vector<float> pruned = pruning->distances(points, Traversal::Linear);
                std::size_t near = 0, differing = 0, inside = 0, escaped = 0;
                const float slack = 1e-4f * glm::length(size);
                for (std::size_t i = 0; i < points.size(); ++i) {
                    if (std::abs(whole[i]) < margin) {
                        ++near;
                        if (std::abs(pruned[i] - whole[i]) > 1e-5f * std::max(1.0f, std::abs(whole[i]))) ++differing;
                    }
                    if (whole[i] <= 0.0f) {
                        ++inside;
                        const glm::vec3& p = points[i];
                        if (!glm::all(glm::greaterThanEqual(p, moving.min - slack)) || !glm::all(glm::lessThanEqual(p, moving.max + slack))) ++escaped;
                    }
                }
                EXPECT_GT(onSurface, 0u);
                EXPECT_GE(near, onSurface);
                EXPECT_EQ(differing, 0u) << "pruned programs that differ from the moved tree near its surface";
                EXPECT_GT(inside, 0u);
                EXPECT_EQ(escaped, 0u) << "points inside the moved group but outside its bound";
            }
        }
    }
}

// The motion moves each leaf its own way, never farther than its reach, and comes back after a
// period; a still scene, or a leaf of no reach, stays put.
TEST(LeafMotion, EachLeafSwingsItsOwnWayWithinItsReach) {
    const SceneMotion motion{.amplitude = 0.3f, .periodSeconds = 2.0f};
    float longest = 0.0f;
    std::vector<glm::vec3> atOneTime;
    for (std::uint32_t leaf = 0; leaf < 1000; ++leaf) {
        for (double t = 0.0; t < 4.0; t += 0.13) {
            const glm::vec3 d = leafMotionOffset(motion, 0.3f, leaf, t);
            EXPECT_LE(glm::length(d), 0.3f);
            longest = std::max(longest, glm::length(d));
            const glm::vec3 later = leafMotionOffset(motion, 0.3f, leaf, t + 2.0);
            EXPECT_NEAR(glm::length(later - d), 0.0f, 1e-5f);
        }
        atOneTime.push_back(leafMotionOffset(motion, 0.3f, leaf, 0.5));
    }
    EXPECT_GT(longest, 0.29f);
    std::sort(atOneTime.begin(), atOneTime.end(), [](const glm::vec3& a, const glm::vec3& b) { return a.x < b.x; });
    EXPECT_EQ(std::adjacent_find(atOneTime.begin(), atOneTime.end()), atOneTime.end()) << "two leaves moved alike";
    EXPECT_EQ(leafMotionOffset(SceneMotion{}, 0.3f, 7, 0.5), glm::vec3(0.0f));
    EXPECT_EQ(leafMotionOffset(motion, 0.0f, 7, 0.5), glm::vec3(0.0f));
}

// The grid prunes: on LipschitzPruning's scenes its programs evaluate a small part of the tree,
// a fifth of the cells or more are empty (most of the rest are split cells' finer cells, near the
// surface), and no program needs more than the tree.
TEST(CsgPruningGrid, CellsEvaluateAFractionOfTheTree) {
    for (const char* file : {"lp/trees.json", "lp/molecule.json"}) {
        SCOPED_TRACE(file);
        const Scene scene = loadScene(kScenesDir / file);
        const SceneObject& object = scene.objects.at(0);
        std::vector<gpu::GpuCsgNode> nodes;
        CsgTree tree;
        const CsgProgramRange whole = appendCsgProgram(object, nodes, &tree);
        ASSERT_EQ(tree.nodes[0].childCount, object.children.size());
        std::vector<std::uint32_t> words;
        CsgPruningStats stats;
        const CsgGridPlacement grid = appendCsgPruningGrid(tree, whole, csgPruningRegion(object), csgPruningMargin(object), {}, nodes, words, &stats);
        EXPECT_EQ(grid.firstWord, 0u);
        EXPECT_EQ(stats.fullLeaves, whole.leaves);
        EXPECT_GT(stats.emptyCells, stats.cells / 5);
        EXPECT_EQ(stats.targetCells, kCsgGridCellsDefault);
        EXPECT_LT(stats.meanLeaves, 0.2 * whole.leaves);
        EXPECT_LE(stats.maxLeaves, whole.leaves);
        EXPECT_GT(stats.splitCells, 0u);
        EXPECT_EQ(stats.words, words.size());
    }
}

// A grid's operators whose k is one of the kCsgBlendSlots radii the tree applies most find it in
// the group's record (its params1, csg_eval.glsl csgOperatorBlend), named by their words;
// the others, and the whole program's operators, keep it in their own records (slot 0).
TEST(CsgPruningGrid, OperatorsOfTheMostAppliedBlendRadiiFindThemInSlots) {
    const SceneObject object = manyBlendsTree();
    std::vector<gpu::GpuCsgNode> nodes;
    CsgTree tree;
    const CsgProgramRange whole = appendCsgProgram(object, nodes, &tree);
    std::vector<std::uint32_t> words;
    const CsgGridPlacement grid = appendCsgPruningGrid(tree, whole, csgPruningRegion(object), csgPruningMargin(object), {.targetCells = 512}, nodes, words);
    EXPECT_EQ(grid.blendSlots, glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));
    std::array<std::uint32_t, gpu::kCsgBlendSlots + 1> bySlot{};
    for (std::uint32_t i = 0; i < nodes.size(); ++i) {
        const gpu::GpuCsgNode& record = nodes[i];
        if (record.info.x == gpu::kCsgLeaf) continue;
        const float k = record.params0.x;
        const std::uint32_t slot = i < whole.first + whole.count ? 0u : k == 0.1f ? 1u : k == 0.2f ? 2u : k == 0.3f ? 3u : 0u;
        SCOPED_TRACE("record " + std::to_string(i) + ", k " + std::to_string(k));
        EXPECT_EQ(record.info.y, slot);
        EXPECT_EQ((csgProgramWord(i, record) >> gpu::kCsgWordBlendShift) & gpu::kCsgWordBlendMask, slot);
        if (i >= whole.first + whole.count) ++bySlot[slot];
    }
    EXPECT_EQ(bySlot, (std::array<std::uint32_t, 4>{4u, 2u, 2u, 2u})) << "each grid operator record once, both stackings";

    // LipschitzPruning's molecule: one radius, every operator slotted.
    const Scene molecule = loadScene(kScenesDir / "lp/molecule.json");
    std::vector<gpu::GpuCsgNode> moleculeNodes;
    CsgTree moleculeTree;
    const CsgProgramRange moleculeWhole = appendCsgProgram(molecule.objects.at(0), moleculeNodes, &moleculeTree);
    words.clear();
    const CsgGridPlacement moleculeGrid = appendCsgPruningGrid(moleculeTree, moleculeWhole, csgPruningRegion(molecule.objects[0]),
                                                               csgPruningMargin(molecule.objects[0]), {.targetCells = 512}, moleculeNodes, words);
    EXPECT_EQ(moleculeGrid.blendSlots, glm::vec4(moleculeTree.nodes[0].blend, 0.0f, 0.0f, 0.0f));
}

// The build prunes each cell from what a box about twice its size kept, not from the whole tree
// (CsgPruningOptions::buildBlock): the same words and records, on LipschitzPruning's scenes, the
// hand-written groups and random trees, still and moving, coarse and fine.
TEST(CsgPruningGrid, BuildingInBlocksGivesEveryCellItsOwnProgram) {
    for (const auto& [name, scene] : pruningTestScenes({"good/csg.json", "lp/test.json", "lp/trees.json", "lp/molecule.json"}, 5, 6)) {
        for (const SceneObject& object : scene.objects) {
            if (!object.isGroup()) continue;
            for (const auto& [cells, reach] : {std::pair{512u, 0.0f}, std::pair{kCsgGridCellsDefault, 0.0f}, std::pair{4096u, 0.02f}}) {
                SCOPED_TRACE(name + ", " + std::to_string(cells) + " cells, reach " + std::to_string(reach));
                std::vector<gpu::GpuCsgNode> nodes;
                CsgTree tree;
                const CsgProgramRange whole = appendCsgProgram(object, nodes, &tree);
                if (tree.nodes[0].childCount == 0) continue;
                const auto build = [&](std::uint32_t block) {
                    std::vector<gpu::GpuCsgNode> records = nodes;
                    std::vector<std::uint32_t> words;
                    const CsgPruningOptions options{.targetCells = cells, .motionReach = reach, .buildBlock = block};
                    appendCsgPruningGrid(tree, whole, csgPruningRegion(object, reach), csgPruningMargin(object), options, records, words);
                    return std::pair{records, words};
                };
                const auto [blockRecords, blockWords] = build(8);
                const auto [cellRecords, cellWords] = build(1);
                EXPECT_EQ(blockWords, cellWords);
                ASSERT_EQ(blockRecords.size(), cellRecords.size());
                EXPECT_EQ(std::memcmp(blockRecords.data(), cellRecords.data(), blockRecords.size() * sizeof(gpu::GpuCsgNode)), 0);
            }
        }
    }
}

// The trace pipelines compile only the types packObjects reports (sdf_primitives.glsl
// kPrimitiveTypes): a type missing here would render as nothing.
TEST(CsgPacking, PrimitiveTypesAreTheObjectsAndEveryGroupsLeaves) {
    const Scene scene = sceneOf({
        primitive(PrimitiveType::Torus, {1.0f, 0.25f}, {3, 0, 0}),
        group(CsgOperator::Union, 0.1f, {primitive(PrimitiveType::Box, {0.5f, 0.5f, 0.5f}, {}),
                                         group(CsgOperator::Subtraction, 0.0f, {primitive(PrimitiveType::Mandelbulb, {}, {}),
                                                                                primitive(PrimitiveType::Sphere, {0.5f}, {})})}),
    });
    const std::vector<ObjectBound> bounds(scene.objects.size());
    const auto bit = [](PrimitiveType type) { return 1u << static_cast<std::uint32_t>(type); };
    EXPECT_EQ(packObjects(scene, bounds, CsgPruning::None).primitiveTypes,
              bit(PrimitiveType::Torus) | bit(PrimitiveType::Csg) | bit(PrimitiveType::Box) | bit(PrimitiveType::Mandelbulb) |
                  bit(PrimitiveType::Sphere));
    const Scene spheres = sceneOf({primitive(PrimitiveType::Sphere, {1.0f}, {}), primitive(PrimitiveType::Sphere, {2.0f}, {4, 0, 0})});
    EXPECT_EQ(packObjects(spheres, std::vector<ObjectBound>(2), CsgPruning::None).primitiveTypes, bit(PrimitiveType::Sphere));
}

// kCsgFramedLeaves tells the trace shader whether a leaf may be rotated or scaled: a group whose
// leaves, nested groups included, are only translated leaves it out; one rotation, one scale (of
// a leaf or of a nested group, which its leaves' frames take) or a rotated top-level group's
// leaves, which stay in the group's frame, do not (or do) set it.
TEST(CsgPacking, FramedLeavesAreThoseRotatedOrScaledInTheirGroup) {
    const auto framed = [](const Scene& scene) {
        const std::vector<ObjectBound> bounds(scene.objects.size());
        return (packObjects(scene, bounds, CsgPruning::None).primitiveTypes >> gpu::kCsgFramedLeaves) & 1u;
    };
    const SceneObject sphere = primitive(PrimitiveType::Sphere, {0.5f}, {1, 2, 3});
    SceneObject nested = group(CsgOperator::Union, 0.1f, {sphere, primitive(PrimitiveType::Box, {0.5f, 0.5f, 0.5f}, {-1, 0, 0})});
    EXPECT_EQ(framed(sceneOf({group(CsgOperator::Union, 0.1f, {sphere, nested})})), 0u);
    SceneObject rotatedTop = group(CsgOperator::Union, 0.1f, {sphere, nested});
    rotatedTop.rotationDegrees = glm::vec3(0.0f, 30.0f, 0.0f);
    rotatedTop.scale = 2.0f;
    EXPECT_EQ(framed(sceneOf({rotatedTop})), 0u);
    SceneObject rotatedLeaf = sphere;
    rotatedLeaf.rotationDegrees = glm::vec3(10.0f, 0.0f, 0.0f);
    EXPECT_EQ(framed(sceneOf({group(CsgOperator::Union, 0.1f, {rotatedLeaf, nested})})), 1u);
    SceneObject scaledNested = nested;
    scaledNested.scale = 0.5f;
    EXPECT_EQ(framed(sceneOf({group(CsgOperator::Union, 0.1f, {sphere, scaledNested})})), 1u);
    // A rotated primitive outside every group is the object's own frame, not a leaf's.
    EXPECT_EQ(framed(sceneOf({rotatedLeaf, group(CsgOperator::Union, 0.1f, {sphere, nested})})), 0u);
}

// A cell program's word carries its record's operator, stacking and blend slot (gpu_types.h,
// kCsgWord*), which csg_eval.glsl reads in place of the record's info.x, info.w and k: all three,
// for every operator, both stackings and every slot, and the index in full up to the last one the
// bits hold.
TEST(CsgPacking, ProgramWordsCarryTheRecordsOperatorAndStacking) {
    const auto decode = [](std::uint32_t word) {
        return std::array{word & gpu::kCsgWordRecordMask, (word >> gpu::kCsgWordRecordBits) & gpu::kCsgWordOperatorMask,
                          (word & gpu::kCsgWordSwapped) != 0u ? 1u : 0u, (word >> gpu::kCsgWordBlendShift) & gpu::kCsgWordBlendMask};
    };
    std::vector<gpu::GpuCsgNode> nodes;
    appendCsgProgram(group(CsgOperator::Union, 0.1f, {primitive(PrimitiveType::Sphere, {0.5f}, {})}), nodes);
    const gpu::GpuCsgNode leaf = nodes.front();
    ASSERT_EQ(leaf.info.x, gpu::kCsgLeaf);
    EXPECT_EQ(decode(csgProgramWord(7, leaf)), (std::array{7u, gpu::kCsgLeaf, 0u, 0u}));
    EXPECT_EQ(decode(csgProgramWord(gpu::kCsgWordRecordMask, leaf)), (std::array{gpu::kCsgWordRecordMask, gpu::kCsgLeaf, 0u, 0u}));
    for (CsgOperator op : {CsgOperator::Union, CsgOperator::Intersection, CsgOperator::Subtraction}) {
        for (bool swap : {false, true}) {
            for (std::uint32_t slot = 0; slot <= gpu::kCsgBlendSlots; ++slot) {
                const gpu::GpuCsgNode record = csgOperatorRecord(op, 0.25f, swap, slot);
                EXPECT_EQ(decode(csgProgramWord(123456, record)), (std::array{123456u, record.info.x, swap ? 1u : 0u, slot}));
            }
        }
    }
    EXPECT_THROW(csgProgramWord(gpu::kCsgWordRecordMask + 1u, leaf), std::invalid_argument);
    EXPECT_THROW(csgProgramWord(0, csgOperatorRecord(CsgOperator::Union, 0.25f, false, gpu::kCsgBlendSlots + 1u)), std::invalid_argument);
}

TEST(CsgStack, LeftDeepChainsNeedTwoAndEachLaterNestingOneMore) {
    const SceneObject leaf = primitive(PrimitiveType::Sphere, {1.0f}, {});
    std::vector<SceneObject> many(1000, leaf);
    EXPECT_EQ(csgStackNeed(group(CsgOperator::Union, 0.1f, many)), 2u);
    SceneObject g = leaf;
    for (std::size_t depth = 1; depth <= 20; ++depth) {
        g = group(CsgOperator::Union, 0.0f, {leaf, leaf, g});
        EXPECT_EQ(csgStackNeed(g), depth + 1);
    }
    // The first two count in either order: a deep first or second child costs nothing extra.
    EXPECT_EQ(csgStackNeed(group(CsgOperator::Subtraction, 0.0f, {leaf, g})), csgStackNeed(g));
    // A program holds no more than the rule says: the records push and pop to that depth.
    std::vector<gpu::GpuCsgNode> nodes;
    const SceneObject fits = group(CsgOperator::Union, 0.0f, {leaf, leaf, group(CsgOperator::Union, 0.0f, {leaf, leaf, leaf})});
    const CsgProgramRange range = appendCsgProgram(fits, nodes);
    std::size_t depth = 0, most = 0;
    for (const gpu::GpuCsgNode& n : nodes) {
        depth = n.info.x == gpu::kCsgLeaf ? depth + 1 : depth - 1;
        most = std::max(most, depth);
    }
    EXPECT_EQ(depth, 1u);
    EXPECT_EQ(most, csgStackNeed(fits));
    EXPECT_EQ(range.leaves, 5u);
    EXPECT_EQ(range.count, 9u); // 5 leaves, 2 + 2 operators
}

TEST(CsgBounds, OperatorsBoundAsTheirRulesSay) {
    const SceneObject a = primitive(PrimitiveType::Box, {1, 1, 1}, {-1, 0, 0});
    const SceneObject b = primitive(PrimitiveType::Box, {1, 1, 1}, {1, 0, 0});
    const Aabb smoothUnion = csgGroupAabb(group(CsgOperator::Union, 0.4f, {a, b}));
    EXPECT_FLOAT_EQ(smoothUnion.min.x, -2.1f);
    EXPECT_FLOAT_EQ(smoothUnion.max.y, 1.1f);
    const Aabb inter = csgGroupAabb(group(CsgOperator::Intersection, 0.4f, {a, b}));
    EXPECT_FLOAT_EQ(inter.min.x, 0.0f);
    EXPECT_FLOAT_EQ(inter.max.x, 0.0f);
    const Aabb minus = csgGroupAabb(group(CsgOperator::Subtraction, 0.4f, {a, b}));
    EXPECT_FLOAT_EQ(minus.min.x, -2.0f);
    EXPECT_FLOAT_EQ(minus.max.x, 0.0f);
    // Disjoint operands of an intersection: nothing inside, a point-sized bound.
    const SceneObject far = primitive(PrimitiveType::Sphere, {0.5f}, {10, 0, 0});
    const Aabb empty = csgGroupAabb(group(CsgOperator::Intersection, 0.0f, {a, far}));
    EXPECT_EQ(empty.min, empty.max);
}

// Groups written and read back are the same scene: the same text again.
TEST(CsgFormat, GroupsRoundTripThroughTheWriter) {
    for (const char* file : {"good/csg.json", "lp/test.json", "lp/trees.json", "lp/molecule.json"}) {
        const Scene scene = loadScene(kScenesDir / file);
        const std::string text = sceneToJson(scene);
        EXPECT_EQ(sceneToJson(parseScene(text, file)), text) << file;
    }
    // The imports are the writer's own output: reading and writing them changes no byte.
    for (const char* file : {"lp/test.json", "lp/trees.json", "lp/molecule.json"}) {
        std::ifstream in(kScenesDir / file);
        std::stringstream contents;
        contents << in.rdbuf();
        EXPECT_EQ(sceneToJson(loadScene(kScenesDir / file)), contents.str()) << file;
    }
}

TEST(CsgFormat, ImportsKeepLipschitzPruningsTreeSizes) {
    const Scene trees = loadScene(kScenesDir / "lp" / "trees.json");
    ASSERT_EQ(trees.objects.size(), 1u);
    EXPECT_EQ(csgLeafCount(trees.objects[0]), 186u);
    const Scene molecule = loadScene(kScenesDir / "lp" / "molecule.json");
    ASSERT_EQ(molecule.objects.size(), 1u);
    // Its chain of 1 000 smooth unions of one blend radius is one group.
    EXPECT_EQ(molecule.objects[0].children.size(), 1001u);
    EXPECT_EQ(csgStackNeed(molecule.objects[0]), 2u);
}

} // namespace
} // namespace hart
