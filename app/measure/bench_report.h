// What a reader of a `hart bench` run wants first: per view (scene, camera, size) the fastest
// configuration, its median and spread, and how much faster than brute force it is; printed at
// the end of the run, and in report.md beside every case's times and counters. Both are made from
// the cases as results.json holds them (toJson(BenchRecord), or a resumed run's earlier cases).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hart {

// One case, the fields the summary and report.md show.
struct BenchReportCase {
    std::string id, scene, camera, bounds, bvh, traversal, path;
    double relaxation = 0.0;
    std::uint32_t width = 0, height = 0;
    std::uint64_t objects = 0;
    std::uint64_t frames = 0; // timed
    double medianMs = 0.0, p5Ms = 0.0, p95Ms = 0.0;
    std::uint64_t hitPixels = 0;
    double stepsPerPixel = 0.0, sdfEvalsPerPixel = 0.0, boundEvalsPerPixel = 0.0, bvhNodesPerPixel = 0.0;
    std::string image, heatmap; // relative to the output folder
};

// Reads a case object; a field it lacks keeps its default.
BenchReportCase benchReportCase(const nlohmann::json& caseJson);

// "bounds=box", "bounds=none bvh=box/pruned", "bounds=none traversal=ray path=tiled": the fields that
// set one case of a view apart from another, as tools/bench_report.py labels them.
std::string configurationLabel(const BenchReportCase& c);

// Brute force: every object's distance at every step, no early out, no BVH, no culling (bounds,
// bvh and traversal none; the plan records no traversal for BVH none), unrelaxed.
bool isBruteForce(const BenchReportCase& c);

// A view's cases: same scene, camera and size.
struct BenchView {
    std::vector<const BenchReportCase*> cases; // in run order
    const BenchReportCase* fastest = nullptr;  // smallest GPU median
    const BenchReportCase* bruteForce = nullptr; // on the fragment path if it ran there, else another; null if none ran

    // bruteForce's median over c's; none without a brute-force case.
    std::optional<double> speedup(const BenchReportCase& c) const;
};

// The views in the order their first case ran.
std::vector<BenchView> benchViews(const std::vector<BenchReportCase>& cases);

// The device's floor for one image size and kind of pass: a trivial pass that traces nothing,
// timed by hart bench as a case is (run.floors in results.json). pass: "constant" (every pixel
// one colour) or "rays" (each pixel its camera ray's direction: ray generation alone).
struct BenchFloor {
    std::uint32_t width = 0, height = 0;
    std::string path; // "fragment", or "compute" (the compute and tiled paths' dispatch)
    std::string pass;
    std::uint64_t frames = 0;
    double medianMs = 0.0, p5Ms = 0.0, p95Ms = 0.0;
};

// The kind of pass whose floor a case's path is compared with: compute for the compute and tiled paths.
std::string floorPathOf(const std::string& path);

// run.floors, in order; empty for a run without them (one an older hart wrote).
std::vector<BenchFloor> benchFloors(const nlohmann::json& run);

// The ray-generation floor of c's size and kind of pass; null when the run has none.
const BenchFloor* floorFor(const std::vector<BenchFloor>& floors, const BenchReportCase& c);

// The floors as lines for the end of a run: "Floor ...:" then one row per size and kind of pass; "" without any.
std::string formatBenchFloors(const std::vector<BenchFloor>& floors);

// The end-of-run table: one row per view with the fastest configuration, its median [p5-p95], its
// frames and its speedup over brute force ("—" where the run has no brute-force case for the view).
std::string formatBenchSummary(const std::vector<BenchReportCase>& cases);

// report.md: the run (suite, device, commit, command, timing), the summary table (with each view's
// fastest median over its floor where the run has floors), the floors, then per scene a table of every case (configuration, median, p5-p95, frames, speedup over brute force, the
// counters, links to its image and heatmap), and the plots (names in plots/) if there are any.
std::string benchReportMarkdown(const nlohmann::json& run, const std::vector<BenchReportCase>& cases, const std::vector<std::string>& plots);

} // namespace hart
