#include "measure/bench_results.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "util/atomic_file.h"

namespace hart {
namespace {

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

} // namespace

nlohmann::json toJson(const FrameStatistics& s) {
    return {{"frames", s.frames}, {"median_ms", s.median}, {"trimmed_mean_ms", s.trimmedMean}, {"mean_ms", s.mean},
            {"p5_ms", s.p5}, {"p95_ms", s.p95}, {"min_ms", s.min}, {"max_ms", s.max}};
}

nlohmann::json toJson(const BenchRecord& r) {
    nlohmann::json j = {{"id", r.id},
            {"scene", r.scene},
            {"camera", r.camera},
            {"bounds", r.bounds},
            {"bvh", r.bvh},
            {"traversal", r.traversal},
            {"path", r.path},
            {"relaxation", r.relaxation},
            {"csg_pruning", r.csgPruning},
            {"bvh_nodes", r.bvhNodes},
            {"bvh_build_ms", r.bvhBuildMs},
            {"width", r.width},
            {"height", r.height},
            {"objects", r.objects},
            {"warmup_frames", r.warmupFrames},
            {"gpu", toJson(r.gpu)},
            {"wall", toJson(r.wall)},
            {"gpu_frame_ms", r.gpuMs},
            {"wall_frame_ms", r.wallMs},
            {"counters", toJson(r.cost)},
            {"bounds_ms", r.boundsMs},
            {"auto_bounds", r.autoBounds},
            {"auto_bounds_ms", r.autoBoundsMs},
            {"image", r.image},
            {"heatmap", r.heatmap}};
    if (!r.csgGrid.is_null()) j["csg_grid"] = r.csgGrid; // results.json only: a case of a scene with pruned CSG groups
    if (!r.motion.is_null()) j["motion"] = r.motion;     // results.json only: a case of a moving scene
    return j;
}

namespace {

// The first columns, in the order results.csv has always had them (the counters under their JSON
// names since: sdf_evals_per_pixel was evals_per_pixel, bvh_nodes_per_pixel was nodes_per_pixel).
constexpr std::string_view kLeadingColumns[] = {
    "id", "scene", "camera", "bounds", "bvh", "traversal", "path", "relaxation", "width", "height", "objects",
    "frames", "median_ms", "trimmed_mean_ms", "p5_ms", "p95_ms", "min_ms", "max_ms", "wall_median_ms",
    "hit_pixels", "miss_pixels", "hit_ratio", "mean_steps_hit", "mean_steps_miss", "steps_per_pixel",
    "sdf_evals_per_pixel", "bound_evals_per_pixel", "bvh_nodes_per_pixel", "step_limit_pixels", "non_finite_pixels"};

// Fields of a case that hold more than one value: in results.json only.
constexpr std::string_view kJsonOnlyFields[] = {"gpu_frame_ms", "wall_frame_ms", "auto_bounds", "csg_grid", "motion"};

// Objects of a case whose fields are columns, and what their names are prefixed with.
struct CsvSection {
    std::string_view key;
    std::string_view prefix;
};
constexpr CsvSection kCsvSections[] = {{"gpu", ""}, {"wall", "wall_"}, {"counters", ""}};

template <typename Range>
bool contains(const Range& names, std::string_view name) {
    return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

// Every scalar a record writes (toJson of a default one has them all), the leading ones first.
std::vector<BenchCsvColumn> makeColumns() {
    std::vector<BenchCsvColumn> all;
    const nlohmann::json shape = toJson(BenchRecord{});
    for (const auto& [key, value] : shape.items()) {
        if (contains(kJsonOnlyFields, key)) continue;
        const auto section = std::find_if(std::begin(kCsvSections), std::end(kCsvSections), [&](const CsvSection& s) { return s.key == key; });
        if (section != std::end(kCsvSections)) {
            for (const auto& [field, fieldValue] : value.items()) {
                if (fieldValue.is_structured()) throw std::logic_error("results.csv: " + key + "." + field + " is not a single value");
                all.push_back({std::string(section->prefix) + field, key, field});
            }
        } else if (value.is_structured()) {
            throw std::logic_error("results.csv: case field " + key + " is neither a value, a section nor results.json-only");
        } else {
            all.push_back({key, "", key});
        }
    }
    std::vector<BenchCsvColumn> columns;
    for (std::string_view name : kLeadingColumns) {
        const auto it = std::find_if(all.begin(), all.end(), [&](const BenchCsvColumn& c) { return c.name == name; });
        if (it == all.end()) throw std::logic_error("results.csv: leading column " + std::string(name) + " is no field of a case");
        columns.push_back(std::move(*it));
        all.erase(it);
    }
    for (BenchCsvColumn& c : all) {
        const bool repeated = std::any_of(columns.begin(), columns.end(), [&](const BenchCsvColumn& d) { return d.name == c.name; });
        if (repeated) throw std::logic_error("results.csv: two fields would be column " + c.name);
        columns.push_back(std::move(c));
    }
    return columns;
}

std::string csvCell(const nlohmann::json* value) {
    if (value == nullptr || value->is_null() || value->is_structured()) return "";
    if (value->is_string()) return value->get_ref<const std::string&>();
    if (value->is_number_float()) return number(value->get<double>());
    return value->dump(); // integers, booleans
}

} // namespace

const std::vector<BenchCsvColumn>& benchCsvColumns() {
    static const std::vector<BenchCsvColumn> columns = makeColumns();
    return columns;
}

const nlohmann::json* benchCsvValue(const nlohmann::json& caseJson, const BenchCsvColumn& column) {
    if (!caseJson.is_object()) return nullptr;
    const nlohmann::json* holder = &caseJson;
    if (!column.section.empty()) {
        const auto section = caseJson.find(column.section);
        if (section == caseJson.end() || !section->is_object()) return nullptr;
        holder = &*section;
    }
    const auto it = holder->find(column.key);
    return it == holder->end() ? nullptr : &*it;
}

std::string benchCsvHeader() {
    std::string header;
    for (const BenchCsvColumn& c : benchCsvColumns()) header += (header.empty() ? "" : ",") + c.name;
    return header + "\n";
}

std::string benchCsvRow(const nlohmann::json& caseJson) {
    std::string row;
    bool first = true;
    for (const BenchCsvColumn& c : benchCsvColumns()) {
        if (!first) row += ",";
        first = false;
        row += csvCell(benchCsvValue(caseJson, c));
    }
    return row + "\n";
}

void writeBenchResults(const std::filesystem::path& dir, const nlohmann::json& run, const FinishedCases& finished,
                       const std::vector<BenchRecord>& records) {
    nlohmann::json cases = nlohmann::json::array();
    for (const nlohmann::json& c : finished.cases) cases.push_back(c);
    for (const BenchRecord& r : records) cases.push_back(toJson(r));
    std::string csv = benchCsvHeader();
    for (const nlohmann::json& c : cases) csv += benchCsvRow(c);
    writeFileAtomically(dir / "results.json", nlohmann::json{{"run", run}, {"cases", cases}}.dump(1) + "\n");
    writeFileAtomically(dir / "results.csv", csv);
}

} // namespace hart
