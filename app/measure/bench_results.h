// One benchmark run's results: a record per finished case, written to results.json and
// results.csv after every case (atomically), so an interrupted run keeps what it finished.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "measure/cost_summary.h"
#include "measure/frame_statistics.h"

namespace hart {

struct BenchRecord {
    std::string id;
    std::string scene;         // the scene file's stem / the suite's scene name
    std::string camera;
    std::string bounds;
    std::string bvh = "none";
    std::string traversal = "none";
    std::string path = "fragment";
    float relaxation = 0.0f;
    std::uint32_t bvhNodes = 0;
    double bvhBuildMs = 0.0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::size_t objects = 0;
    std::size_t warmupFrames = 0;
    std::vector<double> gpuMs; // every timed frame, in order
    std::vector<double> wallMs;
    FrameStatistics gpu;
    FrameStatistics wall;
    CostSummary cost;
    double boundsMs = 0.0;
    nlohmann::json autoBounds;  // bounds=auto: what was chosen and the model's costs (null otherwise)
    double autoBoundsMs = 0.0;  // its counting renders
    std::string image;         // relative to the output folder
    std::string heatmap;
};

nlohmann::json toJson(const BenchRecord& record);

// The CSV header and one row; columns documented in README.
std::string benchCsvHeader();
std::string benchCsvRow(const BenchRecord& record);

// Cases an earlier, interrupted run finished, as its files hold them (kept verbatim on resume).
struct FinishedCases {
    std::vector<nlohmann::json> cases;
    std::vector<std::string> csvRows; // each with its newline
};

// results.json: {"run": run, "cases": [finished..., records...]} and results.csv, both replaced atomically.
void writeBenchResults(const std::filesystem::path& dir, const nlohmann::json& run, const FinishedCases& finished,
                       const std::vector<BenchRecord>& records);

} // namespace hart
