// results.csv, made from each case's results.json object: every counter a column under its JSON
// name, header and rows alike, and the same rows from a case read back for --resume.
#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "measure/bench_results.h"
#include "temporary_directory.h"
#include "util/text_file.h"

namespace hart {
namespace {

std::vector<std::string> cells(std::string line) {
    if (!line.empty() && line.back() == '\n') line.pop_back();
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string cell;
    while (std::getline(in, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back(); // a last empty cell
    return out;
}

std::string sixDigits(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

// Every field different from its default, so that a cell read from the wrong field shows.
BenchRecord sampleRecord() {
    BenchRecord r;
    r.id = "high-close-none-600x400";
    r.scene = "high";
    r.camera = "close";
    r.bounds = "none";
    r.bvh = "box";
    r.traversal = "ray";
    r.path = "tiled";
    r.relaxation = 0.25f;
    r.bvhNodes = 31;
    r.bvhBuildMs = 1.5;
    r.width = 600;
    r.height = 400;
    r.objects = 16;
    r.warmupFrames = 3;
    r.gpuMs = {2.0, 3.0, 4.0};
    r.wallMs = {2.5, 3.5, 4.5};
    r.gpu = {.frames = 3, .trimmedMean = 3.0, .median = 3.0, .p5 = 2.1, .p95 = 3.9, .min = 2.0, .max = 4.0, .mean = 3.0};
    r.wall = {.frames = 3, .trimmedMean = 3.5, .median = 3.5, .p5 = 2.6, .p95 = 4.4, .min = 2.5, .max = 4.5, .mean = 3.5};
    r.cost = {.pixels = 240000, .hitPixels = 100000, .missPixels = 140000, .stepLimitPixels = 7, .nonFinitePixels = 1,
              .meanStepsHit = 41.5, .meanStepsMiss = 12.25, .stepsPerPixel = 24.4375, .sdfEvalsPerPixel = 390.0,
              .sdfEvalsPerPixelHit = 664.0, .sdfEvalsPerPixelMiss = 194.5, .boundEvalsPerPixel = 0.0,
              .nodesVisitedPerPixel = 9.5, .nodesVisitedPerPixelHit = 12.0, .nodesVisitedPerPixelMiss = 7.75,
              .simd8StepEfficiency = 0.8125, .simd32StepEfficiency = 0.640625};
    r.boundsMs = 0.5;
    r.autoBounds = nlohmann::json{{"modelled_cost", 1.0}};
    r.autoBoundsMs = 12.0;
    r.image = "images/high-close-none-600x400.png";
    r.heatmap = "heatmaps/high-close-none-600x400.png";
    return r;
}

// The text a cell holds for a JSON value.
std::string expectedCell(const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_float()) return sixDigits(v.get<double>());
    return v.dump();
}

TEST(BenchResults, EveryJsonCounterIsACsvColumnUnderItsName) {
    const nlohmann::json c = toJson(sampleRecord());
    const std::vector<std::string> header = cells(benchCsvHeader());
    const std::vector<std::string> row = cells(benchCsvRow(c));
    ASSERT_EQ(row.size(), header.size());
    const auto cellOf = [&](const std::string& column) -> std::string {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == column) return row[i];
        }
        ADD_FAILURE() << "results.csv has no column " << column;
        return {};
    };
    ASSERT_FALSE(c.at("counters").empty());
    for (const auto& [name, value] : c.at("counters").items()) EXPECT_EQ(cellOf(name), expectedCell(value)) << "counters." << name;
    for (const auto& [name, value] : c.at("gpu").items()) EXPECT_EQ(cellOf(name), expectedCell(value)) << "gpu." << name;
    for (const auto& [name, value] : c.at("wall").items()) EXPECT_EQ(cellOf("wall_" + name), expectedCell(value)) << "wall." << name;
    for (const auto& [name, value] : c.items()) {
        if (value.is_primitive()) {
            EXPECT_EQ(cellOf(name), expectedCell(value)) << name;
        }
    }
}

TEST(BenchResults, CsvColumnsAreUniqueAndTheLeadingOnesKeepTheirOrder) {
    const std::string header = benchCsvHeader();
    EXPECT_EQ(header.rfind("id,scene,camera,bounds,bvh,traversal,path,relaxation,width,height,objects,frames,median_ms,"
                           "trimmed_mean_ms,p5_ms,p95_ms,min_ms,max_ms,wall_median_ms,hit_pixels,miss_pixels,hit_ratio,"
                           "mean_steps_hit,mean_steps_miss,steps_per_pixel,sdf_evals_per_pixel,bound_evals_per_pixel,"
                           "bvh_nodes_per_pixel,step_limit_pixels,non_finite_pixels,",
                           0),
              0u)
        << header;
    const std::vector<std::string> names = cells(header);
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << header;
    ASSERT_EQ(names.size(), benchCsvColumns().size());
    for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], benchCsvColumns()[i].name);
    // The per-frame series and the auto-bounds record are results.json's alone.
    for (const char* jsonOnly : {"gpu_frame_ms", "wall_frame_ms", "auto_bounds"}) EXPECT_EQ(std::count(names.begin(), names.end(), jsonOnly), 0);
}

TEST(BenchResults, ACaseReadBackFromResultsJsonGivesTheSameRow) {
    const nlohmann::json c = toJson(sampleRecord());
    EXPECT_EQ(benchCsvRow(nlohmann::json::parse(c.dump(1))), benchCsvRow(c));
}

TEST(BenchResults, AFieldTheCaseLacksIsAnEmptyCell) {
    nlohmann::json c = toJson(sampleRecord());
    c["counters"].erase("simd8_step_efficiency");
    const std::vector<std::string> header = cells(benchCsvHeader());
    const std::vector<std::string> row = cells(benchCsvRow(c));
    ASSERT_EQ(row.size(), header.size());
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == "simd8_step_efficiency") {
            EXPECT_EQ(row[i], "");
        } else {
            EXPECT_NE(row[i], "") << header[i];
        }
    }
}

TEST(BenchResults, WritesARowPerFinishedCaseThenPerRecord) {
    const TemporaryDirectory dir("bench_results_rows");
    BenchRecord second = sampleRecord();
    second.id = "second";
    const nlohmann::json first = nlohmann::json::parse(toJson(sampleRecord()).dump(1)); // as --resume reads it
    writeBenchResults(dir.path(), nlohmann::json{{"suite", "quick"}}, FinishedCases{.cases = {first}}, {second});
    EXPECT_EQ(readTextFile(dir.path() / "results.csv"), benchCsvHeader() + benchCsvRow(first) + benchCsvRow(toJson(second)));
    const nlohmann::json results = nlohmann::json::parse(readTextFile(dir.path() / "results.json"));
    ASSERT_EQ(results.at("cases").size(), 2u);
    EXPECT_EQ(results.at("cases")[0].at("id"), sampleRecord().id);
    EXPECT_EQ(results.at("cases")[1].at("id"), "second");
}

} // namespace
} // namespace hart
