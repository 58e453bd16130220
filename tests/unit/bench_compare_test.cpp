// `hart bench --compare` on hand-made results: which counter changes fail, what is only reported,
// and the one-line errors for a malformed file; and the bench plan's refusals of requests that
// would repeat a case. No GPU.
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "cli/bench_compare.h"
#include "cli/bench_plan.h"

namespace hart {
namespace {

using Json = nlohmann::json;

Json benchCase(const std::string& id, double medianMs, Json counters) {
    return {{"id", id}, {"gpu", {{"median_ms", medianMs}, {"frames", 5}}}, {"counters", std::move(counters)}};
}

Json linkCounters() {
    return {{"pixels", 4096},         {"hit_pixels", 839},          {"miss_pixels", 3257}, {"hit_ratio", 839.0 / 4096.0},
            {"sdf_evals_per_pixel", 10.0}, {"bound_evals_per_pixel", 0.0}, {"steps_per_pixel", 10.0}};
}

BenchResultsFile results(const std::string& name, Json cases) { return parseBenchResults({{"cases", std::move(cases)}}, name); }

// Compares one case, old counters against the same with `counter` set to `value`.
BenchComparison withCounter(const std::string& counter, const Json& value, const BenchCompareTolerance& tolerance = {}) {
    Json changed = linkCounters();
    changed[counter] = value;
    return compareBenchResults(results("old.json", {benchCase("link", 1.0, linkCounters())}),
                               results("new.json", {benchCase("link", 1.0, changed)}), tolerance);
}

const CounterChange& change(const BenchComparison& comparison, const std::string& counter) {
    for (const CounterChange& c : comparison.cases.at(0).counters) {
        if (c.name == counter) return c;
    }
    throw std::runtime_error("no counter " + counter);
}

std::string parseError(const Json& document) {
    try {
        parseBenchResults(document, "old.json");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(BenchCompare, IdenticalCountersPassAndTimeRatioIsNewOverOld) {
    const BenchComparison c = compareBenchResults(results("old.json", {benchCase("link", 2.0, linkCounters())}),
                                                  results("new.json", {benchCase("link", 3.0, linkCounters())}), {});
    ASSERT_EQ(c.cases.size(), 1u);
    EXPECT_EQ(c.cases[0].id, "link");
    ASSERT_TRUE(c.cases[0].timeRatio);
    EXPECT_DOUBLE_EQ(*c.cases[0].timeRatio, 1.5);
    EXPECT_EQ(c.cases[0].counters.size(), 7u);
    EXPECT_EQ(c.regressions(), 0u);
    EXPECT_TRUE(c.onlyOld.empty());
    EXPECT_TRUE(c.onlyNew.empty());
}

TEST(BenchCompare, TimeNeverFailsHowEverItChanges) {
    const BenchComparison c = compareBenchResults(results("old.json", {benchCase("link", 1.0, linkCounters())}),
                                                  results("new.json", {benchCase("link", 10.0, linkCounters())}), {});
    EXPECT_DOUBLE_EQ(*c.cases[0].timeRatio, 10.0);
    EXPECT_EQ(c.regressions(), 0u);
}

TEST(BenchCompare, HitPixelsMayMoveByTheHitToleranceEitherWay) {
    EXPECT_EQ(withCounter("hit_pixels", 839 + 8).regressions(), 0u);
    EXPECT_EQ(withCounter("hit_pixels", 839 - 8).regressions(), 0u);
    EXPECT_TRUE(change(withCounter("hit_pixels", 839 + 9), "hit_pixels").beyondTolerance);
    EXPECT_TRUE(change(withCounter("hit_pixels", 839 - 9), "hit_pixels").beyondTolerance);
    EXPECT_TRUE(change(withCounter("miss_pixels", 3257 + 9), "miss_pixels").beyondTolerance);
    EXPECT_EQ(withCounter("hit_pixels", 840, {.relative = 0.001, .pixels = 0}).regressions(), 1u);
}

TEST(BenchCompare, HitRatioIsAPixelCountOverTheImage) {
    EXPECT_EQ(withCounter("hit_ratio", (839.0 + 8.0) / 4096.0).regressions(), 0u);
    EXPECT_EQ(withCounter("hit_ratio", (839.0 + 9.0) / 4096.0).regressions(), 1u);
}

TEST(BenchCompare, PerPixelCountersMayChangeByTheRelativeToleranceEitherWay) {
    EXPECT_EQ(withCounter("sdf_evals_per_pixel", 10.009).regressions(), 0u); // +0.09%
    EXPECT_EQ(withCounter("sdf_evals_per_pixel", 9.991).regressions(), 0u);
    EXPECT_EQ(withCounter("sdf_evals_per_pixel", 10.011).regressions(), 1u); // +0.11%: more work
    EXPECT_EQ(withCounter("sdf_evals_per_pixel", 9.989).regressions(), 1u);  // less work is a change too
    EXPECT_EQ(withCounter("steps_per_pixel", 10.05, {.relative = 0.01, .pixels = 8}).regressions(), 0u);
    EXPECT_EQ(withCounter("steps_per_pixel", 10.0000001, {.relative = 0.0, .pixels = 8}).regressions(), 1u);
}

TEST(BenchCompare, ACounterThatWasZeroFailsOnAnyChange) {
    const BenchComparison c = withCounter("bound_evals_per_pixel", 0.5);
    EXPECT_TRUE(change(c, "bound_evals_per_pixel").beyondTolerance);
    EXPECT_EQ(c.regressions(), 1u);
}

TEST(BenchCompare, ACounterLostByTheNewFileFailsOneOnlyTheNewFileHasDoesNot) {
    Json fewer = linkCounters();
    fewer.erase("steps_per_pixel");
    const BenchResultsFile full = results("full.json", {benchCase("link", 1.0, linkCounters())});
    const BenchResultsFile partial = results("partial.json", {benchCase("link", 1.0, fewer)});

    const BenchComparison lost = compareBenchResults(full, partial, {});
    EXPECT_FALSE(change(lost, "steps_per_pixel").newValue);
    EXPECT_TRUE(change(lost, "steps_per_pixel").beyondTolerance);
    EXPECT_EQ(lost.regressions(), 1u);

    const BenchComparison gained = compareBenchResults(partial, full, {});
    EXPECT_FALSE(change(gained, "steps_per_pixel").oldValue);
    EXPECT_EQ(gained.regressions(), 0u);
}

TEST(BenchCompare, CasesMatchByIdAndTheRestAreListed) {
    const BenchComparison c = compareBenchResults(
        results("old.json", {benchCase("a", 1.0, linkCounters()), benchCase("b", 1.0, linkCounters()), benchCase("gone", 1.0, linkCounters())}),
        results("new.json", {benchCase("added", 1.0, linkCounters()), benchCase("b", 4.0, linkCounters()), benchCase("a", 2.0, linkCounters())}),
        {});
    ASSERT_EQ(c.cases.size(), 2u);
    EXPECT_EQ(c.cases[0].id, "b");
    EXPECT_DOUBLE_EQ(*c.cases[0].timeRatio, 4.0);
    EXPECT_EQ(c.cases[1].id, "a");
    EXPECT_DOUBLE_EQ(*c.cases[1].timeRatio, 2.0);
    EXPECT_EQ(c.onlyOld, std::vector<std::string>{"gone"});
    EXPECT_EQ(c.onlyNew, std::vector<std::string>{"added"});
    EXPECT_EQ(c.regressions(), 0u);
}

TEST(BenchCompare, ACountersOnlyFileHasNoTimeRatio) {
    const BenchResultsFile pinned = results("pinned.json", {{{"id", "link"}, {"counters", linkCounters()}}});
    const BenchComparison c = compareBenchResults(pinned, results("new.json", {benchCase("link", 1.0, linkCounters())}), {});
    EXPECT_FALSE(c.cases[0].timeRatio);
    EXPECT_EQ(c.regressions(), 0u);
}

TEST(BenchCompare, TheVerboseReportShowsEachCounterAbsoluteAndInPercent) {
    const std::string text = formatComparison(withCounter("hit_pixels", 848), {}, true);
    EXPECT_NE(text.find("link: time new/old 1.000\n"), std::string::npos) << text;
    // 839 -> 848: +9 pixels, 9 / 839 = +1.073%.
    EXPECT_NE(text.find("    hit_pixels                           839 ->            848  +9 (+1.073%)  BEYOND TOLERANCE\n"),
              std::string::npos) << text;
    EXPECT_NE(text.find("    sdf_evals_per_pixel                   10 ->             10  +0 (+0.000%)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("1 case(s) compared, 1 counter regression(s) beyond tolerance (0.1% relative, pixel counts +-8), "
                        "0 case(s) only in old, 0 only in new\n"),
              std::string::npos) << text;
}

// Without --verbose: the time ratio of every case, and of the counters only those that moved.
TEST(BenchCompare, TheReportShowsOnlyTheCountersThatMoved) {
    const std::string text = formatComparison(withCounter("hit_pixels", 848), {});
    const std::string expected =
        "link: time new/old 1.000\n"
        "    hit_pixels                           839 ->            848  +9 (+1.073%)  BEYOND TOLERANCE\n"
        "time new/old: geometric mean 1.000 over 1 case(s) (reported, never a failure)\n"
        "1 case(s) compared, 1 counter regression(s) beyond tolerance (0.1% relative, pixel counts +-8), "
        "0 case(s) only in old, 0 only in new\n";
    EXPECT_EQ(text, expected);
    // A move within tolerance is shown too, without the verdict.
    EXPECT_NE(formatComparison(withCounter("sdf_evals_per_pixel", 10.005), {})
                  .find("\n    sdf_evals_per_pixel                   10 ->         10.005  +0.005 (+0.050%)\n"),
              std::string::npos);
}

TEST(BenchCompare, NothingMovedIsTheTimeRatiosAndTheSummary) {
    const BenchResultsFile run = results("run.json", {benchCase("a", 1.0, linkCounters()), benchCase("b", 2.0, linkCounters())});
    EXPECT_EQ(formatComparison(compareBenchResults(run, run, {}), {}),
              "a: time new/old 1.000\n"
              "b: time new/old 1.000\n"
              "time new/old: geometric mean 1.000 over 2 case(s) (reported, never a failure)\n"
              "2 case(s) compared, 0 counter regression(s) beyond tolerance (0.1% relative, pixel counts +-8), "
              "0 case(s) only in old, 0 only in new\n");
}

TEST(BenchCompare, TheVerboseReportNamesCountersTheOldFileLacksOnOneLinePerCase) {
    const BenchResultsFile pinned = results("pinned.json", {{{"id", "link"}, {"counters", {{"hit_pixels", 839}}}}});
    const std::string text =
        formatComparison(compareBenchResults(pinned, results("new.json", {benchCase("link", 1.0, linkCounters())}), {}), {}, true);
    EXPECT_NE(text.find("link: time new/old n/a (a file without gpu.median_ms)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("    not in the old file: bound_evals_per_pixel, hit_ratio, miss_pixels, pixels, sdf_evals_per_pixel, "
                        "steps_per_pixel\n"),
              std::string::npos) << text;
    EXPECT_EQ(text.find("    pixels "), std::string::npos) << text;
}

// A counters-only file pins a few counters of many cases: the rest are named once for the run.
TEST(BenchCompare, TheReportNamesCountersTheOldFileLacksOnceForAllCases) {
    const BenchResultsFile pinned =
        results("pinned.json", {{{"id", "a"}, {"counters", {{"hit_pixels", 839}}}}, {{"id", "b"}, {"counters", {{"hit_pixels", 839}}}}});
    const std::string text = formatComparison(
        compareBenchResults(pinned, results("new.json", {benchCase("a", 1.0, linkCounters()), benchCase("b", 1.0, linkCounters())}), {}), {});
    EXPECT_EQ(text,
              "a: time new/old n/a (a file without gpu.median_ms)\n"
              "b: time new/old n/a (a file without gpu.median_ms)\n"
              "not in the old file, so not compared: bound_evals_per_pixel, hit_ratio, miss_pixels, pixels, sdf_evals_per_pixel, "
              "steps_per_pixel\n"
              "2 case(s) compared, 0 counter regression(s) beyond tolerance (0.1% relative, pixel counts +-8), "
              "0 case(s) only in old, 0 only in new\n");
}

TEST(BenchCompare, TheReportListsCasesInOneFileOnly) {
    const std::string text = formatComparison(
        compareBenchResults(results("old.json", {benchCase("gone", 1.0, linkCounters())}),
                            results("new.json", {benchCase("added", 1.0, linkCounters())}), {}),
        {});
    EXPECT_NE(text.find("only in old: gone\n"), std::string::npos) << text;
    EXPECT_NE(text.find("only in new: added\n"), std::string::npos) << text;
    EXPECT_NE(text.find("0 case(s) compared"), std::string::npos) << text;
}

// reportComparison's status and its stderr; its report on stdout is dropped.
std::pair<int, std::string> report(const BenchResultsFile& oldRun, const BenchResultsFile& newRun) {
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const int status = reportComparison(oldRun, newRun, {});
    ::testing::internal::GetCapturedStdout();
    return {status, ::testing::internal::GetCapturedStderr()};
}

TEST(BenchCompare, NoCaseInCommonFailsSinceNothingWasChecked) {
    const BenchResultsFile gone = results("old.json", {benchCase("gone", 1.0, linkCounters())});
    const BenchResultsFile added = results("new.json", {benchCase("added", 1.0, linkCounters())});
    EXPECT_EQ(report(gone, added), std::pair(1, std::string("hart: no case in common between new.json (1 case(s)) and old.json (1 case(s)): "
                                                            "nothing was compared\n")));
    EXPECT_EQ(report(results("old.json", Json::array()), results("new.json", Json::array())).first, 1);
    EXPECT_EQ(report(gone, results("new.json", Json::array())).first, 1);
    // One case in common is a comparison: the others are only listed.
    EXPECT_EQ(report(gone, results("new.json", {benchCase("added", 1.0, linkCounters()), benchCase("gone", 1.0, linkCounters())})),
              std::pair(0, std::string()));
}

TEST(BenchCompare, MalformedFilesNameTheFileAndTheField) {
    EXPECT_EQ(parseError(Json::array()), "old.json: top level: expected an object, got array");
    EXPECT_EQ(parseError({{"run", Json::object()}}), "old.json: cases: missing");
    EXPECT_EQ(parseError({{"cases", Json::object()}}), "old.json: cases: expected an array, got object");
    EXPECT_EQ(parseError({{"cases", {benchCase("a", 1.0, linkCounters()), {{"counters", linkCounters()}}}}}),
              "old.json: cases[1].id: missing");
    EXPECT_EQ(parseError({{"cases", {{{"id", 7}, {"counters", linkCounters()}}}}}), "old.json: cases[0].id: expected a non-empty string");
    EXPECT_EQ(parseError({{"cases", {{{"id", "a"}}}}}), "old.json: cases[0].counters: missing");
    EXPECT_EQ(parseError({{"cases", {{{"id", "a"}, {"counters", Json::object()}}}}}), "old.json: cases[0].counters: expected an object of numbers");
    EXPECT_EQ(parseError({{"cases", {{{"id", "a"}, {"gpu", 1.5}, {"counters", linkCounters()}}}}}),
              "old.json: cases[0].gpu: expected an object, got number");
    Json badCounter = linkCounters();
    badCounter["hit_pixels"] = "839";
    EXPECT_EQ(parseError({{"cases", {benchCase("a", 1.0, badCounter)}}}), "old.json: cases[0].counters.hit_pixels: expected a number, got string");
    EXPECT_EQ(parseError({{"cases", {{{"id", "a"}, {"gpu", {{"frames", 3}}}, {"counters", linkCounters()}}}}}),
              "old.json: cases[0].gpu.median_ms: missing");
    EXPECT_EQ(parseError({{"cases", {benchCase("a", 1.0, linkCounters()), benchCase("a", 1.0, linkCounters())}}}),
              "old.json: cases[1].id: duplicate id a");
}

TEST(BenchCompare, UnreadableFilesSayWhy) {
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "bench_compare_test";
    std::filesystem::create_directories(dir);
    const std::filesystem::path missing = dir / "no_such_results.json";
    const std::filesystem::path notJson = dir / "not_json.json";
    std::ofstream(notJson) << "{\"cases\": [";
    const auto error = [](const std::filesystem::path& path) {
        try {
            loadBenchResults(path);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(error(missing), missing.string() + ": cannot read file: No such file or directory");
    EXPECT_EQ(error(dir), dir.string() + ": cannot read file: Is a directory");
    EXPECT_EQ(error(notJson).rfind(notJson.string() + ": not valid JSON: ", 0), 0u) << error(notJson);
}

TEST(BenchCompare, ARealQuickRunMatchesItselfExactly) {
    const BenchResultsFile run = loadBenchResults(std::filesystem::path(HART_TEST_DATA_DIR) / "data/bench_quick_results.json");
    ASSERT_EQ(run.cases.size(), 4u);
    EXPECT_EQ(run.cases[0].id, "link-close-none-64x64");
    const BenchComparison c = compareBenchResults(run, run, {.relative = 0.0, .pixels = 0});
    EXPECT_EQ(c.cases.size(), 4u);
    EXPECT_EQ(c.regressions(), 0u);
}

std::string configsError(const std::string& configs) {
    try {
        parseConfigAxes(configs);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string planError(const std::vector<std::string>& sceneFiles) {
    BenchPlanRequest request;
    request.sceneFiles = sceneFiles;
    try {
        makeBenchPlan(request);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(BenchPlan, ConfigsThatWouldRepeatACaseAreRefused) {
    EXPECT_EQ(configsError("bounds=none,none"), "--configs bounds: none listed twice");
    EXPECT_EQ(configsError("bvh=none,box,box"), "--configs bvh: box listed twice");
    EXPECT_EQ(configsError("traversal=paper path=compute,fragment,compute"), "--configs path: compute listed twice");
    EXPECT_EQ(configsError("relaxation=0.5,0.5"), "--configs relaxation: 0.5 listed twice");
    EXPECT_EQ(configsError("relaxation=0.5,0.50"), "--configs relaxation: 0.5 and 0.50 are the same value");
    EXPECT_EQ(configsError("relaxation=0,-0"), "--configs relaxation: 0 and -0 are the same value");
}

TEST(BenchPlan, AKeyGivenTwiceIsRefusedNotOverridden) {
    EXPECT_EQ(configsError("bounds=none bounds=box"), "--configs bounds: given twice (list all its values once, e.g. bounds=a,b)");
    EXPECT_EQ(configsError("bvh=box relaxation=0.5 bvh=sphere"), "--configs bvh: given twice (list all its values once, e.g. bvh=a,b)");
}

TEST(BenchPlan, EmptyConfigValuesAreRefused) {
    const std::string empty = ": an empty value (expected values separated by single commas, e.g. bounds=a,b)";
    EXPECT_EQ(configsError("bounds=none,,box"), "--configs bounds=none,,box" + empty);
    EXPECT_EQ(configsError("bounds=,none"), "--configs bounds=,none" + empty);
    EXPECT_EQ(configsError("bounds=none,"), "--configs bounds=none," + empty);
    EXPECT_EQ(configsError("bounds="), "--configs bounds=: no values after '='");
}

TEST(BenchPlan, RelaxationsThatAreNotNumbersInRangeAreRefused) {
    EXPECT_EQ(configsError("relaxation=nan"), "--configs relaxation=nan: relaxation nan is not a number in [0, 1)");
    EXPECT_EQ(configsError("relaxation=0,inf"), "--configs relaxation=0,inf: relaxation inf is not a number in [0, 1)");
    EXPECT_EQ(configsError("relaxation=-0.5"), "--configs relaxation=-0.5: relaxation -0.5 is not a number in [0, 1)");
}

TEST(BenchPlan, DistinctConfigsParse) {
    const BenchConfigAxes axes = parseConfigAxes("bounds=none,box  bvh=none,box traversal=paper,ray relaxation=0,0.5 path=fragment,compute");
    EXPECT_EQ(axes.bounds, (std::vector<std::string>{"none", "box"}));
    EXPECT_EQ(axes.bvh, (std::vector<std::string>{"none", "box"}));
    EXPECT_EQ(axes.traversal, (std::vector<std::string>{"paper", "ray"}));
    EXPECT_EQ(axes.relaxation, (std::vector<float>{0.0f, 0.5f}));
    EXPECT_EQ(axes.path, (std::vector<std::string>{"fragment", "compute"}));
}

// The csg suite: LipschitzPruning's two scenes from its default view at its size; the whole
// tree at every step for trees alone (the molecule's takes 20 s a frame).
TEST(BenchPlan, CsgSuiteRunsLipschitzPruningsScenesAtItsSize) {
    BenchPlanRequest request;
    request.suite = "csg";
    const BenchPlan plan = makeBenchPlan(request);
    ASSERT_EQ(plan.scenes.size(), 2u);
    EXPECT_EQ(plan.scenes[0].name, "trees");
    EXPECT_EQ(plan.scenes[1].name, "molecule");
    std::vector<std::string> ids;
    for (const BenchCase& c : plan.cases) {
        ids.push_back(c.id(plan.scenes));
        EXPECT_EQ(c.width, 640u);
        EXPECT_EQ(c.height, 360u);
    }
    // Each configuration with the whole tree and with the pruning grid, side by side.
    EXPECT_EQ(ids, (std::vector<std::string>{"trees-default-none-unpruned-640x360", "trees-default-none-640x360",
                                             "trees-default-scene-unpruned-640x360", "trees-default-scene-640x360",
                                             "trees-default-none-ray-unpruned-640x360", "trees-default-none-ray-640x360",
                                             "molecule-default-scene-unpruned-640x360", "molecule-default-scene-640x360",
                                             "molecule-default-scene-ray-unpruned-640x360", "molecule-default-scene-ray-640x360"}));
}

// The scaling suite runs the walls up to the format's 2 * 10^6 objects; --max-objects stops it
// short without generating the larger walls, and a limit that leaves no case is refused.
TEST(BenchPlan, ScalingSuiteGoesToTwoMillionAndMaxObjectsStopsIt) {
    BenchPlanRequest request;
    request.suite = "scaling";
    request.maxObjects = 1024;
    const BenchPlan small = makeBenchPlan(request);
    std::set<std::size_t> counts;
    for (const BenchCase& c : small.cases) counts.insert(small.scenes[c.scene].objects.size());
    EXPECT_EQ(counts, (std::set<std::size_t>{16, 64, 256, 1024}));
    EXPECT_EQ(small.scenes.size(), 4u) << "the larger walls are not generated";

    BenchPlanRequest minimal;
    minimal.sceneFiles = {std::string(HART_TEST_DATA_DIR) + "/scenes/good/every_primitive.json"};
    minimal.maxObjects = 2;
    try {
        makeBenchPlan(minimal);
        FAIL() << "expected a refusal";
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()), "--max-objects 2: every scene of the plan has more objects");
    }
}

TEST(BenchPlan, TwoScenesOfOneNameAreRefused) {
    const std::string minimal = std::string(HART_TEST_DATA_DIR) + "/scenes/good/minimal.json";
    const std::string sameName = std::string(HART_TEST_DATA_DIR) + "/bench/bench_same_name.json"; // also named "minimal"
    EXPECT_EQ(planError({minimal, minimal}), "--scenes: " + minimal + " listed twice");
    EXPECT_EQ(planError({minimal, sameName}), "--scenes: " + minimal + " and " + sameName + " are both named \"minimal\"");
    EXPECT_EQ(planError({minimal, std::string(HART_TEST_DATA_DIR) + "/scenes/good/link.json"}), "(no error)");
}

TEST(BenchPlan, EverySuiteCaseHasItsOwnId) {
    for (const char* suite : {"paper", "quick"}) {
        BenchPlanRequest request;
        request.suite = suite;
        request.axes = parseConfigAxes("relaxation=0,0.5 path=fragment,compute,auto");
        const BenchPlan plan = makeBenchPlan(request);
        std::set<std::string> ids;
        for (const BenchCase& c : plan.cases) EXPECT_TRUE(ids.insert(c.id(plan.scenes)).second) << suite << ": " << c.id(plan.scenes);
        EXPECT_FALSE(plan.cases.empty()) << suite;
    }
}

// The floor: both trivial passes once per image size and kind of pass that the cases use (the
// compute and tiled paths share the compute dispatch's), from the first such case's view.
TEST(BenchPlan, FloorsCoverEverySizeAndKindOfPassOnce) {
    BenchPlanRequest request;
    request.suite = "quick";
    request.axes = parseConfigAxes("path=fragment,compute,tiled traversal=ray");
    BenchPlan plan = makeBenchPlan(request);
    ASSERT_FALSE(plan.cases.empty());
    BenchCase wide = plan.cases.front();
    wide.width *= 2;
    plan.cases.push_back(wide);
    std::vector<std::string> floors;
    for (const BenchFloorCase& f : benchFloorCases(plan)) {
        floors.push_back(std::to_string(f.width) + "x" + std::to_string(f.height) + " " + f.path + " " + f.pass);
        EXPECT_EQ(plan.scenes[f.scene].name, plan.scenes[plan.cases.front().scene].name);
        EXPECT_NE(plan.scenes[f.scene].findCamera(f.camera), nullptr);
    }
    const std::string size = std::to_string(plan.cases.front().width) + "x" + std::to_string(plan.cases.front().height);
    const std::string wideSize = std::to_string(wide.width) + "x" + std::to_string(wide.height);
    EXPECT_EQ(floors, (std::vector<std::string>{size + " fragment constant", size + " fragment rays", size + " compute constant",
                                                size + " compute rays", wideSize + " fragment constant", wideSize + " fragment rays"}));
}

} // namespace
} // namespace hart
