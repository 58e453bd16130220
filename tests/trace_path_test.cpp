// --path auto (hart render) and path=auto (hart bench): the tiled path for ray culling of
// kTiledPathMinObjects or more objects, the fragment path otherwise.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <tuple>

#include "bench_plan.h"
#include "trace_pipeline.h"

namespace hart {
namespace {

TEST(TracePathChoice, TiledOnlyForRayCullingOfManyObjects) {
    EXPECT_EQ(chooseTracePath(Traversal::Ray, kTiledPathMinObjects), TracePath::Tiled);
    EXPECT_EQ(chooseTracePath(Traversal::Ray, 1000000), TracePath::Tiled);
    EXPECT_EQ(chooseTracePath(Traversal::Ray, kTiledPathMinObjects - 1), TracePath::Fragment);
    for (const Traversal t : {Traversal::Linear, Traversal::Paper, Traversal::Pruned, Traversal::Nearest}) {
        EXPECT_EQ(chooseTracePath(t, 1000000), TracePath::Fragment) << static_cast<int>(t);
    }
    EXPECT_EQ(resolveTracePath("auto", Traversal::Ray, 100, "--path"), TracePath::Tiled);
    EXPECT_EQ(resolveTracePath("compute", Traversal::Ray, 100, "--path"), TracePath::Compute);
    EXPECT_THROW(resolveTracePath("tile", Traversal::Ray, 100, "--path"), std::runtime_error);
}

// On the scaling suite (16 .. 100000 objects) path=auto,tiled runs each configuration once per
// distinct path: auto's choice, and tiled only where ray culling can use it.
TEST(TracePathChoice, BenchAutoBecomesThePathRenderWouldTake) {
    BenchPlanRequest request;
    request.suite = "scaling";
    request.axes.traversal = {"pruned", "ray"};
    request.axes.path = {"auto", "tiled"};
    const BenchPlan plan = makeBenchPlan(request);
    std::map<std::tuple<std::size_t, std::string, std::string, std::string>, std::multiset<std::string>> paths;
    for (const BenchCase& c : plan.cases) paths[{c.scene, c.camera, c.bvh, c.traversal}].insert(c.path);
    ASSERT_FALSE(paths.empty());
    bool sawSmallRay = false, sawLargeRay = false;
    for (const auto& [key, got] : paths) {
        const auto& [scene, camera, bvh, traversal] = key;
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

} // namespace
} // namespace hart
