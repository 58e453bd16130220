// The option tables (app/options/option_values.h): every reader's names come from one row each.
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include "options/option_values.h"
#include "options/shared_flags.h"

namespace hart {
namespace {

template <class Enum>
void expectNamesRoundTrip() {
    std::set<std::string> names;
    for (const auto& row : optionValues<Enum>()) {
        EXPECT_TRUE(names.insert(row.name).second) << row.name << " named twice";
        EXPECT_STREQ(optionName(row.value), row.name);
        if (row.offered) {
            EXPECT_EQ(parseOption<Enum>(row.name, "--flag"), row.value) << row.name;
        }
    }
}

TEST(OptionTables, EveryNameIsUniqueAndParsesBackToItsValue) {
    expectNamesRoundTrip<BoundKind>();
    expectNamesRoundTrip<BoundEstimator>();
    expectNamesRoundTrip<BvhKind>();
    expectNamesRoundTrip<BvhBuildMethod>();
    expectNamesRoundTrip<Traversal>();
    expectNamesRoundTrip<TracePath>();
    expectNamesRoundTrip<Shading>();
}

TEST(OptionTables, AValueNotOfferedIsNamedButNotParsed) {
    EXPECT_STREQ(optionName(Traversal::Linear), "none"); // what bench and --stats report for brute force
    EXPECT_FALSE(findOption<Traversal>("none"));
    EXPECT_EQ(offeredNames<Traversal>(), (std::vector<std::string>{"paper", "pruned", "nearest", "ray"}));
    EXPECT_STREQ(optionName(static_cast<TracePath>(7)), "?");
}

TEST(OptionTables, RefusalNamesTheFlagAndEveryOfferedValue) {
    try {
        parseOption<BvhKind>("octree", "--bvh");
        FAIL() << "octree parsed";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "--bvh octree: expected none, sphere or box");
    }
    EXPECT_EQ(offeredList<TracePath>({"auto"}), "fragment, compute, tiled or auto");
    EXPECT_EQ(offeredHelp<BvhBuildMethod>(), "binned (binned SAH) or paper (the paper's builder)");
}

TEST(OptionTables, ShadingValuesAreTheShadersConstants) {
    EXPECT_EQ(static_cast<std::uint32_t>(Shading::Steps), gpu::kShadingSteps);
    EXPECT_EQ(static_cast<std::uint32_t>(BvhKind::Sphere), gpu::kBvhSphere);
    EXPECT_EQ(static_cast<std::uint32_t>(Traversal::Ray), gpu::kTraversalRay);
    EXPECT_EQ(static_cast<std::uint32_t>(BoundKind::Box), gpu::kBoundBox);
}

TEST(SharedFlags, ParseIntoTheSettingsAndRefuseEmptyCameraAndDevice) {
    CLI::App app;
    AccelerationFlags flags;
    std::string camera, device;
    bool validation = false;
    addAccelerationFlags(app, flags);
    addCameraFlag(app, camera, "camera");
    addDeviceFlags(app, device, validation);
    app.parse("--bounds auto --bvh sphere --bvh-traversal ray --bvh-build paper", false);
    const AccelerationOptions a = parseAccelerationFlags(flags);
    EXPECT_EQ(a.bvh, BvhKind::Sphere);
    EXPECT_EQ(a.traversal, Traversal::Ray);
    EXPECT_EQ(a.bvhBuild, BvhBuildMethod::Paper);
    EXPECT_TRUE(a.autoBounds);
    EXPECT_FALSE(a.bounds);
    for (const char* flag : {"--camera", "--device"}) {
        CLI::App again;
        addCameraFlag(again, camera, "camera");
        addDeviceFlags(again, device, validation);
        EXPECT_THROW(again.parse(std::vector<std::string>{"", flag}), CLI::ValidationError) << flag; // CLI11 takes argv reversed
    }
    CLI::App octree;
    AccelerationFlags f;
    addAccelerationFlags(octree, f);
    EXPECT_THROW(octree.parse("--bvh octree", false), CLI::ValidationError);
}

TEST(SharedFlags, AccelAutoFillsInABoxBvhWithRayCullingAndPaperTheBruteForce) {
    AccelerationFlags flags; // nothing given: --accel auto
    AccelerationOptions a = parseAccelerationFlags(flags);
    EXPECT_EQ(a.bvh, BvhKind::Box);
    EXPECT_EQ(a.traversal, Traversal::Ray);
    EXPECT_EQ(a.bvhBuild, BvhBuildMethod::BinnedSah);
    EXPECT_FALSE(a.bounds); // each object's own
    EXPECT_TRUE(a.bvhByPreset); // so a scene of one leaf traces without it (scene_setup.cpp)
    EXPECT_EQ(accelerationChoice(flags), "--accel auto: bvh box, bvh-traversal ray");

    flags.accel = "paper";
    a = parseAccelerationFlags(flags);
    EXPECT_EQ(a.bvh, BvhKind::None);
    EXPECT_EQ(a.traversal, Traversal::Pruned); // without a BVH: every object at every step
    EXPECT_EQ(accelerationChoice(flags), "--accel paper: bvh none, bvh-traversal pruned");

    // A flag given always wins; --accel fills in only the rest.
    AccelerationFlags given;
    given.bvhTraversal = "pruned";
    a = parseAccelerationFlags(given);
    EXPECT_EQ(a.bvh, BvhKind::Box);
    EXPECT_EQ(a.traversal, Traversal::Pruned);
    EXPECT_EQ(accelerationChoice(given), "--accel auto: bvh box");
    given.bvh = "sphere";
    EXPECT_EQ(parseAccelerationFlags(given).bvh, BvhKind::Sphere);
    EXPECT_EQ(accelerationChoice(given), "");
    // A BVH asked for, by its kind or by how to build it, is built whatever the scene.
    EXPECT_FALSE(parseAccelerationFlags(given).bvhByPreset);
    AccelerationFlags leaves;
    leaves.bvhLeafSize = 2;
    EXPECT_FALSE(parseAccelerationFlags(leaves).bvhByPreset);
    AccelerationFlags build;
    build.bvhBuild = "paper";
    EXPECT_FALSE(parseAccelerationFlags(build).bvhByPreset);
}

TEST(SharedFlags, BuildFlagsWithoutABvhAreRefused) {
    AccelerationFlags flags;
    flags.bvh = "none";
    flags.bvhLeafSize = 8;
    EXPECT_THROW(parseAccelerationFlags(flags), std::runtime_error);
    flags.bvhLeafSize = 0;
    flags.bvhBuild = "paper";
    try {
        parseAccelerationFlags(flags);
        FAIL() << "--bvh-build with --bvh none accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "--bvh-build paper: builds a BVH, and there is none (--bvh none); add --bvh sphere or box");
    }
    AccelerationFlags paper;
    paper.accel = "paper";
    paper.bvhLeafSize = 2;
    try {
        parseAccelerationFlags(paper);
        FAIL() << "--bvh-leaf-size under --accel paper accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "--bvh-leaf-size 2: sizes a BVH's leaves, and there is none (--bvh none by --accel paper); add --bvh sphere or box");
    }
}

} // namespace
} // namespace hart
