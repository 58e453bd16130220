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
    std::string csgPruning = "grid"; // none or grid; grid too for scenes without a CSG group
    nlohmann::json csgGrid;          // the pruning grids' sizes and build time (cli/csg_pruning_json.h); null without any
    nlohmann::json motion;           // a moving scene's (--motion): amplitude, clock, moving leaves, host time to move them; null when still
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

// {"frames", "median_ms", "trimmed_mean_ms", "mean_ms", "p5_ms", "p95_ms", "min_ms", "max_ms"}: a
// case's "gpu" and "wall", and a floor's (run.floors).
nlohmann::json toJson(const FrameStatistics& statistics);

// results.csv is made from each case's JSON object (toJson above), so the two cannot disagree: a
// column for every scalar of it, named as in it. A field of the case is its own column ("scene"),
// and so is each field of "counters" ("sdf_evals_per_pixel") and of "gpu" ("median_ms"); a field
// of "wall" is "wall_" + its name ("wall_median_ms"). The per-frame series and auto_bounds (an
// object of varying fields) are in results.json only. The first columns are in a fixed order; the
// rest follow in the JSON's (alphabetical) order, so a counter added to toJson(CostSummary)
// becomes a column by itself.
struct BenchCsvColumn {
    std::string name;    // the CSV header's
    std::string section; // "" (the case object itself), "gpu", "wall" or "counters"
    std::string key;     // the field in it

    std::string field() const { return section.empty() ? key : section + "." + key; } // "gpu.median_ms", for messages
};

const std::vector<BenchCsvColumn>& benchCsvColumns();

// Where a case object holds a column's value; nullptr when it lacks it (a case an older hart wrote).
const nlohmann::json* benchCsvValue(const nlohmann::json& caseJson, const BenchCsvColumn& column);

// The header line, and the row of one case object (what toJson(BenchRecord) gives, or a case read
// back from results.json): strings as they are, integers in full, other numbers as %.6g, and an
// empty cell for a field the case lacks. Each ends in a newline.
std::string benchCsvHeader();
std::string benchCsvRow(const nlohmann::json& caseJson);

// Cases an earlier, interrupted run finished, as its results.json holds them (kept verbatim on
// resume; their results.csv rows are made from them again).
struct FinishedCases {
    std::vector<nlohmann::json> cases;
};

// results.json: {"run": run, "cases": [finished..., records...]} and results.csv, a row for each
// of those cases in the same order, both replaced atomically.
void writeBenchResults(const std::filesystem::path& dir, const nlohmann::json& run, const FinishedCases& finished,
                       const std::vector<BenchRecord>& records);

} // namespace hart
