// --path auto (hart render, hart-demo) and path=auto (hart bench): the tiled path for ray culling
// of kTiledPathMinObjects objects or more, with or without a BVH, the fragment path otherwise.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli/bench_plan.h"
#include "cli/render_command.h"
#include "temporary_directory.h"
#include "render/trace_pipeline.h"

namespace hart {
namespace {

TEST(TracePathChoice, TiledOnlyForRayCullingOfManyObjects) {
    static_assert(kTiledPathMinObjects > 1);
    EXPECT_EQ(chooseTracePath(Traversal::Ray, kTiledPathMinObjects), TracePath::Tiled);
    EXPECT_EQ(chooseTracePath(Traversal::Ray, 1000000), TracePath::Tiled);
    EXPECT_EQ(chooseTracePath(Traversal::Ray, kTiledPathMinObjects - 1), TracePath::Fragment);
    EXPECT_EQ(chooseTracePath(Traversal::Ray, 1), TracePath::Fragment);
    for (const Traversal t : {Traversal::Linear, Traversal::Paper, Traversal::Pruned, Traversal::Nearest}) {
        EXPECT_EQ(chooseTracePath(t, 1000000), TracePath::Fragment) << static_cast<int>(t);
    }
    EXPECT_EQ(resolveTracePath("auto", Traversal::Ray, 100, "--path"), TracePath::Tiled);
    EXPECT_EQ(resolveTracePath("compute", Traversal::Ray, 100, "--path"), TracePath::Compute);
    EXPECT_THROW(resolveTracePath("tile", Traversal::Ray, 100, "--path"), std::runtime_error);
}

// On the paper suite (1 .. 12 objects) path=auto,tiled runs each configuration once per distinct
// path: auto's choice, and tiled only where ray culling can use it.
TEST(TracePathChoice, BenchAutoBecomesThePathRenderWouldTake) {
    BenchPlanRequest request;
    request.suite = "paper";
    request.axes.traversal = {"pruned", "ray"};
    request.axes.path = {"auto", "tiled"};
    const BenchPlan plan = makeBenchPlan(request);
    std::map<std::tuple<std::size_t, std::string, std::string, std::string, std::string>, std::multiset<std::string>> paths;
    for (const BenchCase& c : plan.cases) paths[{c.scene, c.camera, c.bounds, c.bvh, c.traversal}].insert(c.path);
    ASSERT_FALSE(paths.empty());
    bool sawSmallRay = false, sawLargeRay = false;
    for (const auto& [key, got] : paths) {
        const auto& [scene, camera, bounds, bvh, traversal] = key;
        const std::size_t objects = plan.scenes[scene].objects.size();
        SCOPED_TRACE(std::to_string(objects) + " objects, " + traversal + ", bvh " + bvh);
        if (traversal != "ray") {
            EXPECT_EQ(got, std::multiset<std::string>{"fragment"});
        } else if (objects >= kTiledPathMinObjects) {
            EXPECT_EQ(got, std::multiset<std::string>{"tiled"});
            sawLargeRay = true;
        } else {
            EXPECT_EQ(got, (std::multiset<std::string>{"fragment", "tiled"}));
            sawSmallRay = true;
        }
    }
    EXPECT_TRUE(sawSmallRay);
    EXPECT_TRUE(sawLargeRay);
}

// hart render's default is auto, and --stats says which path ran: the 13-primitive scene with
// ray culling takes the tiled path, with and without a BVH.
TEST(TracePathChoice, RenderRecordsThePathAutoTook) {
    const TemporaryDirectory temporary("hart_trace_path_test");
    const std::filesystem::path& dir = temporary.path();
    for (const std::string bvh : {"none", "box"}) {
        RenderCommandOptions o;
        o.scenePath = std::string(HART_TEST_DATA_DIR) + "/scenes/good/every_primitive.json";
        o.width = 24;
        o.height = 16;
        o.out = (dir / ("image_" + bvh + ".png")).string();
        o.stats = (dir / ("stats_" + bvh + ".json")).string();
        o.acceleration.bvh = bvh;
        o.acceleration.bvhTraversal = "ray";
        o.warmup = 0;
        ASSERT_EQ(runRenderCommand(o), 0);
        std::ifstream in(o.stats);
        const nlohmann::json stats = nlohmann::json::parse(in);
        EXPECT_EQ(stats.at("path_requested"), "auto");
        EXPECT_EQ(stats.at("path"), "tiled") << "bvh " << bvh;
    }
}

// On a device without subgroup ballot and vote in compute shaders, auto takes the fragment path
// where it would take tiled (an explicit --path tiled is refused: cli.no_subgroup_ops_*).
TEST(TracePathChoice, AutoAvoidsComputePathsTheDeviceCannotRun) {
    DeviceInfo able, unable;
    able.computeSubgroupBallotVote = true;
    EXPECT_EQ(chooseTracePath(able, Traversal::Ray, 100000), TracePath::Tiled);
    EXPECT_EQ(chooseTracePath(unable, Traversal::Ray, 100000), TracePath::Fragment);
    EXPECT_EQ(chooseTracePath(able, Traversal::Pruned, 100000), TracePath::Fragment);

    const TemporaryDirectory temporary("hart_trace_path_no_subgroups");
    RenderCommandOptions o;
    o.scenePath = std::string(HART_TEST_DATA_DIR) + "/scenes/good/every_primitive.json";
    o.width = 24;
    o.height = 16;
    o.out = (temporary.path() / "image.png").string();
    o.stats = (temporary.path() / "stats.json").string();
    o.acceleration.bvhTraversal = "ray"; // 13 objects without a BVH: auto takes tiled where it can
    o.warmup = 0;
    ASSERT_EQ(setenv("HART_FAIL_SUBGROUP_OPS", "1", 1), 0);
    const int status = runRenderCommand(o);
    unsetenv("HART_FAIL_SUBGROUP_OPS");
    ASSERT_EQ(status, 0);
    std::ifstream in(o.stats);
    const nlohmann::json stats = nlohmann::json::parse(in);
    EXPECT_EQ(stats.at("path_requested"), "auto");
    EXPECT_EQ(stats.at("path"), "fragment");
}

} // namespace
} // namespace hart
