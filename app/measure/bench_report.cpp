#include "measure/bench_report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>
#include <type_traits>

#include "measure/frame_statistics.h"

namespace hart {
namespace {

using Json = nlohmann::json;

template <typename T>
T field(const Json& object, const char* key, T fallback) {
    if (!object.is_object()) return fallback;
    const auto it = object.find(key);
    if (it == object.end()) return fallback;
    if constexpr (std::is_same_v<T, std::string>) {
        return it->is_string() ? it->get<std::string>() : fallback;
    } else if constexpr (std::is_unsigned_v<T>) {
        if (it->is_number_unsigned()) return it->get<T>();
        if (it->is_number_integer() && it->get<std::int64_t>() >= 0) return static_cast<T>(it->get<std::int64_t>());
        return fallback;
    } else {
        return it->is_number() ? it->get<T>() : fallback;
    }
}

const Json& section(const Json& object, const char* key) {
    static const Json empty = Json::object();
    if (!object.is_object()) return empty;
    const auto it = object.find(key);
    return it != object.end() && it->is_object() ? *it : empty;
}

std::string printed(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

std::string sizeText(const BenchReportCase& c) { return std::to_string(c.width) + "x" + std::to_string(c.height); }

std::string spreadText(const BenchReportCase& c) { return formatMs(c.p5Ms) + "–" + formatMs(c.p95Ms); }

std::string speedupText(const BenchView& view, const BenchReportCase& c) {
    const std::optional<double> s = view.speedup(c);
    return s ? printed("%.2f", *s) + "×" : "—";
}

// Characters on the screen: UTF-8 continuation bytes take no column ("–", "×", "—").
std::size_t columns(const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

// A plain-text table: each column as wide as its widest cell, numbers right-aligned.
std::string textTable(const std::vector<std::string>& header, const std::vector<bool>& right, const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> width(header.size());
    for (std::size_t i = 0; i < header.size(); ++i) width[i] = columns(header[i]);
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], columns(row[i]));
    }
    std::string text;
    const auto line = [&](const std::vector<std::string>& cells) {
        std::string out = "  ";
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const std::string pad(width[i] - columns(cells[i]), ' ');
            const bool last = i + 1 == cells.size();
            out += right[i] ? pad + cells[i] : cells[i] + (last ? "" : pad);
            if (!last) out += "  ";
        }
        text += out + "\n";
    };
    line(header);
    for (const auto& row : rows) line(row);
    return text;
}

std::string cell(std::string text) {
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.insert(at, "\\");
    for (char& ch : text) {
        if (ch == '\n') ch = ' ';
    }
    return text;
}

std::string markdownTable(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
    std::string text = "|";
    for (const std::string& h : header) text += " " + cell(h) + " |";
    text += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) text += "---|";
    text += "\n";
    for (const auto& row : rows) {
        text += "|";
        for (const std::string& v : row) text += " " + cell(v) + " |";
        text += "\n";
    }
    return text;
}

// Whether the run has cases of more than one size: then the size tells views apart.
bool severalSizes(const std::vector<BenchView>& views) {
    return std::any_of(views.begin(), views.end(), [&](const BenchView& v) {
        return v.cases.front()->width != views.front().cases.front()->width || v.cases.front()->height != views.front().cases.front()->height;
    });
}

std::string runText(const Json& run, const char* key) {
    const auto it = run.is_object() ? run.find(key) : run.end();
    if (!run.is_object() || it == run.end() || it->is_null()) return "?";
    return it->is_string() ? it->get<std::string>() : it->dump();
}

// "2 s and at least 10 frames timed, after 3 warm-up frames".
std::string timingText(const Json& run) {
    std::string text;
    const auto frames = field<std::uint64_t>(run, "frames_per_case", 0);
    const auto minFrames = field<std::uint64_t>(run, "min_frames_per_case", 0);
    if (frames > 0) text = std::to_string(frames) + " frames timed";
    else text = printed("%g", field<double>(run, "seconds_per_case", 0.0)) + " s" + (minFrames ? " and at least " + std::to_string(minFrames) + " frames" : "") + " timed";
    if (run.is_object() && run.contains("warmup_frames")) text += ", after " + runText(run, "warmup_frames") + " warm-up frames";
    return text;
}

} // namespace

BenchReportCase benchReportCase(const Json& c) {
    BenchReportCase r;
    r.id = field<std::string>(c, "id", "");
    r.scene = field<std::string>(c, "scene", "");
    r.camera = field<std::string>(c, "camera", "");
    r.bounds = field<std::string>(c, "bounds", "");
    r.bvh = field<std::string>(c, "bvh", "none");
    r.traversal = field<std::string>(c, "traversal", "none");
    r.path = field<std::string>(c, "path", "fragment");
    r.relaxation = field<double>(c, "relaxation", 0.0);
    r.width = field<std::uint32_t>(c, "width", 0);
    r.height = field<std::uint32_t>(c, "height", 0);
    r.objects = field<std::uint64_t>(c, "objects", 0);
    const Json& gpu = section(c, "gpu");
    r.frames = field<std::uint64_t>(gpu, "frames", 0);
    r.medianMs = field<double>(gpu, "median_ms", 0.0);
    r.p5Ms = field<double>(gpu, "p5_ms", 0.0);
    r.p95Ms = field<double>(gpu, "p95_ms", 0.0);
    const Json& counters = section(c, "counters");
    r.hitPixels = field<std::uint64_t>(counters, "hit_pixels", 0);
    r.stepsPerPixel = field<double>(counters, "steps_per_pixel", 0.0);
    r.sdfEvalsPerPixel = field<double>(counters, "sdf_evals_per_pixel", 0.0);
    r.boundEvalsPerPixel = field<double>(counters, "bound_evals_per_pixel", 0.0);
    r.bvhNodesPerPixel = field<double>(counters, "bvh_nodes_per_pixel", 0.0);
    r.image = field<std::string>(c, "image", "");
    r.heatmap = field<std::string>(c, "heatmap", "");
    return r;
}

std::string configurationLabel(const BenchReportCase& c) {
    std::string label = "bounds=" + c.bounds;
    if (c.bvh != "none") label += " bvh=" + c.bvh + (c.traversal != "none" ? "/" + c.traversal : "");
    else if (c.traversal != "none") label += " traversal=" + c.traversal;
    if (c.relaxation != 0.0) label += " relaxation=" + printed("%g", c.relaxation);
    if (c.path != "fragment") label += " path=" + c.path;
    return label;
}

bool isBruteForce(const BenchReportCase& c) {
    return c.bounds == "none" && c.bvh == "none" && c.traversal == "none" && c.relaxation == 0.0;
}

std::optional<double> BenchView::speedup(const BenchReportCase& c) const {
    if (!bruteForce || !(c.medianMs > 0.0)) return std::nullopt;
    return bruteForce->medianMs / c.medianMs;
}

std::vector<BenchView> benchViews(const std::vector<BenchReportCase>& cases) {
    std::vector<BenchView> views;
    std::map<std::tuple<std::string, std::string, std::uint32_t, std::uint32_t>, std::size_t> index;
    for (const BenchReportCase& c : cases) {
        const auto [it, added] = index.try_emplace({c.scene, c.camera, c.width, c.height}, views.size());
        if (added) views.emplace_back();
        BenchView& view = views[it->second];
        view.cases.push_back(&c);
        if (!view.fastest || c.medianMs < view.fastest->medianMs) view.fastest = &c;
        if (isBruteForce(c) && (!view.bruteForce || (view.bruteForce->path != "fragment" && c.path == "fragment"))) view.bruteForce = &c;
    }
    return views;
}

std::string floorPathOf(const std::string& path) { return path == "fragment" ? "fragment" : "compute"; }

std::vector<BenchFloor> benchFloors(const Json& run) {
    std::vector<BenchFloor> floors;
    const auto it = run.is_object() ? run.find("floors") : run.end();
    if (!run.is_object() || it == run.end() || !it->is_array()) return floors;
    for (const Json& f : *it) {
        BenchFloor floor;
        floor.width = field<std::uint32_t>(f, "width", 0);
        floor.height = field<std::uint32_t>(f, "height", 0);
        floor.path = field<std::string>(f, "path", "");
        floor.pass = field<std::string>(f, "pass", "");
        const Json& gpu = section(f, "gpu");
        floor.frames = field<std::uint64_t>(gpu, "frames", 0);
        floor.medianMs = field<double>(gpu, "median_ms", 0.0);
        floor.p5Ms = field<double>(gpu, "p5_ms", 0.0);
        floor.p95Ms = field<double>(gpu, "p95_ms", 0.0);
        floors.push_back(std::move(floor));
    }
    return floors;
}

const BenchFloor* floorFor(const std::vector<BenchFloor>& floors, const BenchReportCase& c) {
    const std::string path = floorPathOf(c.path);
    for (const BenchFloor& f : floors) {
        if (f.width == c.width && f.height == c.height && f.path == path && f.pass == "rays") return &f;
    }
    return nullptr;
}

namespace {

std::string overFloorText(const std::vector<BenchFloor>& floors, const BenchReportCase& c) {
    const BenchFloor* f = floorFor(floors, c);
    return f && f->medianMs > 0.0 ? printed("%.2f", c.medianMs / f->medianMs) + "×" : "—";
}

// One row per size and kind of pass: each trivial pass's median and spread.
std::vector<std::vector<std::string>> floorRows(const std::vector<BenchFloor>& floors, bool markdown) {
    std::vector<std::vector<std::string>> rows;
    for (const BenchFloor& f : floors) {
        const std::string size = std::to_string(f.width) + "x" + std::to_string(f.height);
        const std::string unit = markdown ? "" : " ms";
        rows.push_back({size, f.path, f.pass, formatMs(f.medianMs) + unit, formatMs(f.p5Ms) + "–" + formatMs(f.p95Ms) + unit, std::to_string(f.frames)});
    }
    return rows;
}

} // namespace

std::string formatBenchFloors(const std::vector<BenchFloor>& floors) {
    if (floors.empty()) return "";
    return "Floor (a pass of the same size and kind that traces nothing: constant = one colour, rays = ray generation alone):\n" +
           textTable({"size", "pass", "work", "median", "p5–p95", "frames"}, {false, false, false, true, true, true}, floorRows(floors, false));
}

std::string formatBenchSummary(const std::vector<BenchReportCase>& cases) {
    const std::vector<BenchView> views = benchViews(cases);
    if (views.empty()) return "";
    const bool sized = severalSizes(views);
    std::vector<std::string> header{"scene", "camera"};
    std::vector<bool> right{false, false};
    if (sized) {
        header.push_back("size");
        right.push_back(false);
    }
    for (const char* h : {"fastest configuration", "median", "p5–p95", "frames", "vs brute force"}) header.push_back(h);
    right.insert(right.end(), {false, true, true, true, true});
    std::vector<std::vector<std::string>> rows;
    for (const BenchView& view : views) {
        const BenchReportCase& c = *view.fastest;
        std::vector<std::string> row{c.scene, c.camera};
        if (sized) row.push_back(sizeText(c));
        row.insert(row.end(), {configurationLabel(c), formatMs(c.medianMs) + " ms", spreadText(c) + " ms", std::to_string(c.frames), speedupText(view, c)});
        rows.push_back(std::move(row));
    }
    return "Fastest configuration per view (GPU time per frame: median and p5–p95 over the timed frames; speedup = brute force's "
           "median / its median):\n" +
           textTable(header, right, rows);
}

std::string benchReportMarkdown(const Json& run, const std::vector<BenchReportCase>& cases, const std::vector<std::string>& plots) {
    const std::vector<BenchView> views = benchViews(cases);
    std::string text = "# hart bench report\n\n";
    std::vector<std::vector<std::string>> meta{{"suite", runText(run, "suite")},
                                               {"device", runText(run, "device")},
                                               {"driver", runText(run, "driver")},
                                               {"Vulkan", runText(run, "vulkan_api")},
                                               {"CPUs", runText(run, "cpu_count")},
                                               {"hart", runText(run, "hart_version") + " (" + runText(run, "hart_commit") + ")"},
                                               {"date", runText(run, "date")},
                                               {"command", "`" + runText(run, "command") + "`"}};
    if (run.is_object() && run.contains("resumed") && run["resumed"].is_array()) {
        for (const Json& r : run["resumed"]) meta.push_back({"resumed", runText(r, "date") + ": `" + runText(r, "command") + "`"});
    }
    meta.push_back({"per case", timingText(run)});
    text += markdownTable({"run", ""}, meta);
    text += "\nTimes are GPU milliseconds per frame, from timestamp queries around the whole pass: the median and the 5th to 95th "
            "percentiles of the timed frames. The speedup is the median of brute force (bounds, BVH and traversal none) in the same "
            "scene, camera and size over the case's median; — where the run has no brute-force case for the view. Counters come "
            "from a separate, untimed counting pass, per pixel over the whole image. results.json holds every frame and "
            "statistic.\n\n";

    const std::vector<BenchFloor> floors = benchFloors(run);
    text += "## Fastest per view\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const BenchView& view : views) {
        const BenchReportCase& c = *view.fastest;
        rows.push_back({c.scene, c.camera, sizeText(c), configurationLabel(c), formatMs(c.medianMs), spreadText(c), std::to_string(c.frames),
                        speedupText(view, c)});
        if (!floors.empty()) rows.back().push_back(overFloorText(floors, c));
    }
    std::vector<std::string> header{"scene", "camera", "size", "fastest configuration", "median ms", "p5–p95 ms", "frames", "speedup over brute force"};
    if (!floors.empty()) header.push_back("over the floor");
    text += markdownTable(header, rows);

    if (!floors.empty()) {
        text += "\n## Floor\n\nWhat the device costs for a pass of each size and kind (the fragment path, or the compute dispatch of the "
                "compute and tiled paths) that traces nothing: `constant` writes one colour, `rays` each pixel's camera ray direction "
                "(ray generation alone). \"Over the floor\" above is the fastest median over the `rays` floor of its size and kind: "
                "how far hart's tracing is from the least any tracer pays on this device.\n\n";
        text += markdownTable({"size", "pass", "work", "median ms", "p5–p95 ms", "frames"}, floorRows(floors, true));
    }

    text += "\n## Cases\n";
    std::vector<std::string> scenes;
    for (const BenchView& view : views) {
        if (std::find(scenes.begin(), scenes.end(), view.cases.front()->scene) == scenes.end()) scenes.push_back(view.cases.front()->scene);
    }
    for (const std::string& scene : scenes) {
        rows.clear();
        std::uint64_t objects = 0;
        for (const BenchView& view : views) {
            if (view.cases.front()->scene != scene) continue;
            for (const BenchReportCase* c : view.cases) {
                objects = c->objects;
                rows.push_back({c->id, configurationLabel(*c), formatMs(c->medianMs), spreadText(*c), std::to_string(c->frames), speedupText(view, *c),
                                std::to_string(c->hitPixels), printed("%.2f", c->stepsPerPixel), printed("%.2f", c->sdfEvalsPerPixel),
                                printed("%.2f", c->boundEvalsPerPixel), printed("%.2f", c->bvhNodesPerPixel),
                                "[image](" + c->image + ") · [heatmap](" + c->heatmap + ")"});
            }
        }
        text += "\n### " + scene + " (" + std::to_string(objects) + (objects == 1 ? " object" : " objects") + ")\n\n";
        text += markdownTable({"case", "configuration", "median ms", "p5–p95 ms", "frames", "speedup over brute force", "hit pixels",
                               "steps/pixel", "SDF evals/pixel", "bound evals/pixel", "BVH nodes/pixel", "files"},
                              rows);
    }
    if (!plots.empty()) {
        text += "\n## Plots\n\nMade by tools/bench_report.py from results.json.\n\n";
        for (const std::string& plot : plots) text += "![" + plot + "](plots/" + plot + ")\n\n";
        text.pop_back();
    }
    return text;
}

} // namespace hart
