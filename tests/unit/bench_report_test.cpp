// hart bench's end-of-run summary and report.md on hand-made cases: the fastest configuration of
// each view, its speedup over brute force (or "—" without one), and the tables. No GPU.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "measure/bench_report.h"

namespace hart {
namespace {

using Json = nlohmann::json;

Json caseJson(const std::string& scene, const std::string& camera, const std::string& bounds, const std::string& bvh,
              const std::string& traversal, double medianMs, const std::string& path = "fragment", unsigned width = 64) {
    const std::string id = scene + "-" + camera + "-" + bounds + (bvh == "none" ? (traversal == "ray" ? "-ray" : "") : "-bvh" + bvh + "-" + traversal) +
                           (path == "fragment" ? "" : "-" + path) + "-" + std::to_string(width) + "x64";
    return {{"id", id},
            {"scene", scene},
            {"camera", camera},
            {"bounds", bounds},
            {"bvh", bvh},
            {"traversal", traversal},
            {"path", path},
            {"relaxation", 0.0},
            {"width", width},
            {"height", 64},
            {"objects", scene == "link" ? 1 : 4},
            {"gpu", {{"frames", 12}, {"median_ms", medianMs}, {"p5_ms", medianMs * 0.9}, {"p95_ms", medianMs * 1.2}}},
            {"counters",
             {{"hit_pixels", 839}, {"steps_per_pixel", 10.5}, {"sdf_evals_per_pixel", 21.25}, {"bound_evals_per_pixel", 0.0},
              {"bvh_nodes_per_pixel", 3.5}}},
            {"image", "images/" + id + ".png"},
            {"heatmap", "heatmaps/" + id + ".png"}};
}

std::vector<BenchReportCase> reportCases(const std::vector<Json>& cases) {
    std::vector<BenchReportCase> out;
    for (const Json& c : cases) out.push_back(benchReportCase(c));
    return out;
}

// The quick suite's shape: link close with bounds none and box; low normal with BVH none and box.
std::vector<BenchReportCase> quickCases() {
    return reportCases({caseJson("link", "close", "none", "none", "none", 2.0), caseJson("link", "close", "box", "none", "none", 0.5),
                        caseJson("low", "normal", "none", "none", "none", 30.0), caseJson("low", "normal", "none", "box", "pruned", 12.0),
                        caseJson("low", "normal", "none", "box", "ray", 3.0)});
}

TEST(BenchReport, ConfigurationLabelsAsTheReportScriptWritesThem) {
    EXPECT_EQ(configurationLabel(benchReportCase(caseJson("a", "c", "box", "none", "none", 1.0))), "bounds=box");
    EXPECT_EQ(configurationLabel(benchReportCase(caseJson("a", "c", "none", "box", "pruned", 1.0))), "bounds=none bvh=box/pruned");
    EXPECT_EQ(configurationLabel(benchReportCase(caseJson("a", "c", "none", "none", "ray", 1.0, "tiled"))),
              "bounds=none traversal=ray path=tiled");
    Json relaxed = caseJson("a", "c", "none", "none", "none", 1.0);
    relaxed["relaxation"] = 0.5;
    EXPECT_EQ(configurationLabel(benchReportCase(relaxed)), "bounds=none relaxation=0.5");
}

TEST(BenchReport, BruteForceIsNoBoundsNoBvhNoTraversalUnrelaxed) {
    EXPECT_TRUE(isBruteForce(benchReportCase(caseJson("a", "c", "none", "none", "none", 1.0))));
    EXPECT_TRUE(isBruteForce(benchReportCase(caseJson("a", "c", "none", "none", "none", 1.0, "compute"))));
    EXPECT_FALSE(isBruteForce(benchReportCase(caseJson("a", "c", "box", "none", "none", 1.0))));
    EXPECT_FALSE(isBruteForce(benchReportCase(caseJson("a", "c", "none", "box", "pruned", 1.0))));
    EXPECT_FALSE(isBruteForce(benchReportCase(caseJson("a", "c", "none", "none", "ray", 1.0))));
    Json relaxed = caseJson("a", "c", "none", "none", "none", 1.0);
    relaxed["relaxation"] = 0.5;
    EXPECT_FALSE(isBruteForce(benchReportCase(relaxed)));
}

TEST(BenchReport, EachViewHasItsFastestAndItsBruteForce) {
    const std::vector<BenchReportCase> cases = quickCases();
    const std::vector<BenchView> views = benchViews(cases);
    ASSERT_EQ(views.size(), 2u);
    EXPECT_EQ(views[0].fastest->id, "link-close-box-64x64");
    EXPECT_EQ(views[0].bruteForce->id, "link-close-none-64x64");
    EXPECT_DOUBLE_EQ(*views[0].speedup(*views[0].fastest), 4.0);
    EXPECT_EQ(views[1].fastest->id, "low-normal-none-bvhbox-ray-64x64");
    EXPECT_DOUBLE_EQ(*views[1].speedup(*views[1].fastest), 10.0);
}

TEST(BenchReport, BruteForceOnTheFragmentPathWhereItRanThere) {
    const std::vector<BenchReportCase> cases = reportCases(
        {caseJson("a", "c", "none", "none", "none", 4.0, "compute"), caseJson("a", "c", "none", "none", "none", 2.0), caseJson("a", "c", "box", "none", "none", 1.0)});
    EXPECT_EQ(benchViews(cases)[0].bruteForce->path, "fragment");
    EXPECT_DOUBLE_EQ(*benchViews(cases)[0].speedup(cases[2]), 2.0);
}

TEST(BenchReport, TheSummaryHasARowPerViewAndADashWithoutBruteForce) {
    std::vector<BenchReportCase> cases = quickCases();
    cases.push_back(benchReportCase(caseJson("high", "close", "none", "box", "pruned", 123.456)));
    EXPECT_EQ(formatBenchSummary(cases),
              "Fastest configuration per view (GPU time per frame: median and p5–p95 over the timed frames; speedup = brute force's "
              "median / its median):\n"
              "  scene  camera  fastest configuration         median          p5–p95  frames  vs brute force\n"
              "  link   close   bounds=box                  0.500 ms  0.450–0.600 ms      12           4.00×\n"
              "  low    normal  bounds=none bvh=box/ray     3.000 ms  2.700–3.600 ms      12          10.00×\n"
              "  high   close   bounds=none bvh=box/pruned  123.5 ms  111.1–148.1 ms      12               —\n");
}

TEST(BenchReport, SizesAreShownWhenTheRunHasSeveral) {
    const std::vector<BenchReportCase> cases = reportCases({caseJson("a", "c", "none", "none", "none", 1.0, "fragment", 64),
                                                            caseJson("a", "c", "none", "none", "none", 2.0, "fragment", 128)});
    const std::string text = formatBenchSummary(cases);
    EXPECT_NE(text.find("  scene  camera  size    fastest configuration"), std::string::npos) << text;
    EXPECT_NE(text.find("  a      c       128x64  bounds=none"), std::string::npos) << text;
}

TEST(BenchReport, TheMarkdownReportHasTheRunTheSummaryAndEveryCase) {
    const Json run{{"suite", "quick"},       {"device", "llvmpipe"},       {"driver", "Mesa 25"}, {"vulkan_api", "1.3.0"},
                   {"cpu_count", 2},         {"hart_version", "0.1.0"},    {"hart_commit", "abc1234"},
                   {"date", "2026-12-18T10:00:00Z"}, {"command", "hart bench --suite quick"}, {"seconds_per_case", 0.5},
                   {"min_frames_per_case", 10}, {"frames_per_case", 0}, {"warmup_frames", 3}};
    const std::string text = benchReportMarkdown(run, quickCases(), {"speedup.png"});
    for (const std::string& line : {
             std::string("| suite | quick |"), std::string("| hart | 0.1.0 (abc1234) |"), std::string("| command | `hart bench --suite quick` |"),
             std::string("| per case | 0.5 s and at least 10 frames timed, after 3 warm-up frames |"),
             std::string("| scene | camera | size | fastest configuration | median ms | p5–p95 ms | frames | speedup over brute force |"),
             std::string("| link | close | 64x64 | bounds=box | 0.500 | 0.450–0.600 | 12 | 4.00× |"),
             std::string("| low | normal | 64x64 | bounds=none bvh=box/ray | 3.000 | 2.700–3.600 | 12 | 10.00× |"),
             std::string("### link (1 object)"), std::string("### low (4 objects)"),
             std::string("| link-close-none-64x64 | bounds=none | 2.000 | 1.800–2.400 | 12 | 1.00× | 839 | 10.50 | 21.25 | 0.00 | 3.50 | "
                         "[image](images/link-close-none-64x64.png) · [heatmap](heatmaps/link-close-none-64x64.png) |"),
             std::string("| low-normal-none-bvhbox-pruned-64x64 | bounds=none bvh=box/pruned | 12.00 | 10.80–14.40 | 12 | 2.50× |"),
             std::string("![speedup.png](plots/speedup.png)")}) {
        EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
    }
    EXPECT_EQ(benchReportMarkdown(run, quickCases(), {}).find("## Plots"), std::string::npos);
}

TEST(BenchReport, ARunOfExactFramesSaysSo) {
    const Json run{{"frames_per_case", 5}, {"seconds_per_case", 0.0}, {"min_frames_per_case", 0}, {"warmup_frames", 1}};
    EXPECT_NE(benchReportMarkdown(run, quickCases(), {}).find("| per case | 5 frames timed, after 1 warm-up frames |"), std::string::npos);
}

Json floorJson(const std::string& path, const std::string& pass, double medianMs) {
    return {{"width", 64}, {"height", 64}, {"path", path}, {"pass", pass}, {"scene", "link"}, {"camera", "close"},
            {"gpu", {{"frames", 40}, {"median_ms", medianMs}, {"p5_ms", medianMs * 0.9}, {"p95_ms", medianMs * 1.1}}}};
}

TEST(BenchReport, EachCaseIsSetAgainstTheRayFloorOfItsSizeAndKindOfPass) {
    const Json run{{"floors", {floorJson("fragment", "constant", 0.2), floorJson("fragment", "rays", 0.25), floorJson("compute", "rays", 0.4)}}};
    const std::vector<BenchFloor> floors = benchFloors(run);
    ASSERT_EQ(floors.size(), 3u);
    EXPECT_EQ(floors[1].pass, "rays");
    EXPECT_EQ(floors[1].frames, 40u);
    EXPECT_DOUBLE_EQ(floors[1].medianMs, 0.25);
    const std::vector<BenchReportCase> cases = reportCases({caseJson("low", "normal", "none", "box", "ray", 3.0, "tiled"),
                                                            caseJson("low", "normal", "none", "box", "ray", 3.0, "fragment"),
                                                            caseJson("low", "normal", "none", "box", "ray", 3.0, "fragment", 128)});
    ASSERT_NE(floorFor(floors, cases[0]), nullptr);
    EXPECT_EQ(floorFor(floors, cases[0])->path, "compute"); // the tiled path's dispatch is a compute one
    EXPECT_EQ(floorFor(floors, cases[1])->pass, "rays");
    EXPECT_EQ(floorFor(floors, cases[2]), nullptr); // no floor of its size
    EXPECT_TRUE(benchFloors(Json{{"suite", "quick"}}).empty());

    const std::string text = benchReportMarkdown(run, quickCases(), {});
    for (const std::string& line : {
             std::string("| scene | camera | size | fastest configuration | median ms | p5–p95 ms | frames | speedup over brute force | over the floor |"),
             std::string("| link | close | 64x64 | bounds=box | 0.500 | 0.450–0.600 | 12 | 4.00× | 2.00× |"),
             std::string("## Floor"), std::string("| 64x64 | fragment | rays | 0.250 | 0.225–0.275 | 40 |")}) {
        EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
    }
    const std::string lines = formatBenchFloors(floors);
    EXPECT_EQ(lines.rfind("Floor (", 0), 0u) << lines;
    EXPECT_NE(lines.find("compute"), std::string::npos) << lines;
    EXPECT_NE(lines.find("0.400 ms"), std::string::npos) << lines;
    EXPECT_EQ(formatBenchFloors({}), "");
    // A run without floors keeps the report it had.
    EXPECT_EQ(benchReportMarkdown(Json::object(), quickCases(), {}).find("over the floor"), std::string::npos);
}

} // namespace
} // namespace hart
