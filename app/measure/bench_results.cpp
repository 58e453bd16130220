#include "measure/bench_results.h"

#include <cstdio>

#include "util/atomic_file.h"

namespace hart {
namespace {

nlohmann::json statisticsJson(const FrameStatistics& s) {
    return {{"frames", s.frames}, {"median_ms", s.median}, {"trimmed_mean_ms", s.trimmedMean}, {"mean_ms", s.mean},
            {"p5_ms", s.p5}, {"p95_ms", s.p95}, {"min_ms", s.min}, {"max_ms", s.max}};
}

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

} // namespace

nlohmann::json toJson(const BenchRecord& r) {
    return {{"id", r.id},
            {"scene", r.scene},
            {"camera", r.camera},
            {"bounds", r.bounds},
            {"bvh", r.bvh},
            {"traversal", r.traversal},
            {"path", r.path},
            {"relaxation", r.relaxation},
            {"bvh_nodes", r.bvhNodes},
            {"bvh_build_ms", r.bvhBuildMs},
            {"width", r.width},
            {"height", r.height},
            {"objects", r.objects},
            {"warmup_frames", r.warmupFrames},
            {"gpu", statisticsJson(r.gpu)},
            {"wall", statisticsJson(r.wall)},
            {"gpu_frame_ms", r.gpuMs},
            {"wall_frame_ms", r.wallMs},
            {"counters", toJson(r.cost)},
            {"bounds_ms", r.boundsMs},
            {"auto_bounds", r.autoBounds},
            {"auto_bounds_ms", r.autoBoundsMs},
            {"image", r.image},
            {"heatmap", r.heatmap}};
}

std::string benchCsvHeader() {
    return "id,scene,camera,bounds,bvh,traversal,path,relaxation,width,height,objects,frames,median_ms,trimmed_mean_ms,p5_ms,p95_ms,"
           "min_ms,max_ms,wall_median_ms,hit_pixels,miss_pixels,hit_ratio,mean_steps_hit,mean_steps_miss,steps_per_pixel,"
           "evals_per_pixel,bound_evals_per_pixel,nodes_per_pixel,step_limit_pixels,non_finite_pixels\n";
}

std::string benchCsvRow(const BenchRecord& r) {
    const CostSummary& c = r.cost;
    const double hitRatio = c.pixels ? static_cast<double>(c.hitPixels) / static_cast<double>(c.pixels) : 0.0;
    std::string row = r.id + "," + r.scene + "," + r.camera + "," + r.bounds + "," + r.bvh + "," + r.traversal + "," + r.path + "," + number(r.relaxation) + "," + std::to_string(r.width) + "," +
                      std::to_string(r.height) + "," + std::to_string(r.objects) + "," + std::to_string(r.gpu.frames);
    for (double v : {r.gpu.median, r.gpu.trimmedMean, r.gpu.p5, r.gpu.p95, r.gpu.min, r.gpu.max, r.wall.median}) row += "," + number(v);
    row += "," + std::to_string(c.hitPixels) + "," + std::to_string(c.missPixels);
    for (double v : {hitRatio, c.meanStepsHit, c.meanStepsMiss, c.stepsPerPixel, c.sdfEvalsPerPixel, c.boundEvalsPerPixel, c.nodesVisitedPerPixel}) {
        row += "," + number(v);
    }
    row += "," + std::to_string(c.stepLimitPixels) + "," + std::to_string(c.nonFinitePixels) + "\n";
    return row;
}

void writeBenchResults(const std::filesystem::path& dir, const nlohmann::json& run, const FinishedCases& finished,
                       const std::vector<BenchRecord>& records) {
    nlohmann::json cases = nlohmann::json::array();
    std::string csv = benchCsvHeader();
    for (const nlohmann::json& c : finished.cases) cases.push_back(c);
    for (const std::string& row : finished.csvRows) csv += row;
    for (const BenchRecord& r : records) {
        cases.push_back(toJson(r));
        csv += benchCsvRow(r);
    }
    writeFileAtomically(dir / "results.json", nlohmann::json{{"run", run}, {"cases", cases}}.dump(1) + "\n");
    writeFileAtomically(dir / "results.csv", csv);
}

} // namespace hart
