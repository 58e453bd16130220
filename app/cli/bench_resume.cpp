#include "cli/bench_resume.h"

#include "scene/scene.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cli/bench_compare.h"
#include "util/flag_checks.h"
#include "scene/scene.h"

namespace hart {
namespace {

std::string printed(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// run.settings of an interrupted run, read field by field: a bad file is refused as one line that
// names the field, and values the command line would refuse are refused here too.
class SettingsReader {
public:
    SettingsReader(const nlohmann::json& object, std::filesystem::path path) : settings(object), file(std::move(path)) {}

    std::string text(const char* name) const {
        const nlohmann::json& v = field(name);
        if (!v.is_string()) bad(name, std::string("expected a string, got ") + v.type_name());
        return v.get<std::string>();
    }

    std::vector<std::string> texts(const char* name) const {
        const nlohmann::json& v = field(name);
        if (!v.is_array()) bad(name, std::string("expected an array of strings, got ") + v.type_name());
        std::vector<std::string> out;
        for (const nlohmann::json& item : v) {
            if (!item.is_string()) bad(name, std::string("expected an array of strings, got an element of type ") + item.type_name());
            out.push_back(item.get<std::string>());
        }
        return out;
    }

    // A whole number in [min, max] (for most, 0: the option was not given).
    unsigned count(const char* name, unsigned max, unsigned min = 0) const {
        const nlohmann::json& v = field(name);
        if (!v.is_number()) bad(name, std::string("expected a number, got ") + v.type_name());
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() > max || v.get<std::uint64_t>() < min) {
            bad(name, "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) + ", got " + v.dump());
        }
        return v.get<unsigned>();
    }

    bool has(const char* name) const { return settings.contains(name); }

    double number(const char* name, double min, double max) const {
        const nlohmann::json& v = field(name);
        if (!v.is_number()) bad(name, std::string("expected a number, got ") + v.type_name());
        const double d = v.get<double>();
        if (!(d >= min && d <= max)) bad(name, "expected a number from " + printed(min) + " to " + printed(max) + ", got " + v.dump());
        return d;
    }

    bool flag(const char* name) const {
        const nlohmann::json& v = field(name);
        if (!v.is_boolean()) bad(name, std::string("expected true or false, got ") + v.type_name());
        return v.get<bool>();
    }

private:
    const nlohmann::json& field(const char* name) const {
        const auto it = settings.find(name);
        if (it == settings.end()) bad(name, "missing");
        return *it;
    }

    [[noreturn]] void bad(const char* name, const std::string& what) const { badResume(file, std::string("run.settings.") + name + ": " + what); }

    const nlohmann::json& settings;
    std::filesystem::path file;
};

} // namespace

void badResume(const std::filesystem::path& file, const std::string& what) {
    throw std::runtime_error("--resume: " + file.string() + ": " + what);
}

nlohmann::json benchSettingsJson(const BenchCommandOptions& o) {
    std::vector<std::string> scenes;
    for (const std::string& file : o.scenes) scenes.push_back(std::filesystem::absolute(file).lexically_normal().string());
    return {{"suite", o.suite}, {"scenes", scenes}, {"configs", o.configs}, {"seconds", o.seconds}, {"min_frames", o.minFrames},
            {"frames", o.frames},
            {"warmup", o.warmup}, {"width", o.width}, {"height", o.height}, {"max_objects", o.maxObjects}, {"motion", o.motion}, {"csg_cells", o.csgCells}, {"device", o.device},
            {"validation", o.validation}};
}

nlohmann::json readInterruptedRun(const BenchCommandOptions& o, BenchCommandOptions& settings, FinishedCases& finished) {
    const std::filesystem::path dir = o.resume;
    const std::filesystem::path jsonPath = dir / "results.json";
    nlohmann::json results;
    try {
        results = loadJsonFile(jsonPath);
        parseBenchResults(results, jsonPath.string()); // its cases, checked as --compare checks them
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("--resume: ") + e.what());
    }
    const auto run = results.find("run");
    if (run == results.end()) badResume(jsonPath, "run: missing (not written by a hart bench that can resume)");
    if (!run->is_object()) badResume(jsonPath, std::string("run: expected an object, got ") + run->type_name());
    const auto s = run->find("settings");
    if (s == run->end()) badResume(jsonPath, "run.settings: missing (not written by a hart bench that can resume)");
    if (!s->is_object()) badResume(jsonPath, std::string("run.settings: expected an object, got ") + s->type_name());

    // The limits are the command line's (addBenchCommand).
    const SettingsReader read(*s, jsonPath);
    settings.suite = read.text("suite");
    settings.scenes = read.texts("scenes");
    settings.configs = read.text("configs");
    settings.seconds = read.number("seconds", kBenchMinSeconds, kBenchMaxSeconds);
    // A run of a hart from before --min-frames resumes with its default, as that run would now.
    settings.minFrames = read.has("min_frames") ? read.count("min_frames", kBenchMaxFrames, 1) : kBenchDefaultMinFrames;
    settings.frames = read.count("frames", kBenchMaxFrames);
    settings.warmup = read.count("warmup", kBenchMaxWarmup);
    settings.width = read.count("width", kMaxImageSide);
    settings.height = read.count("height", kMaxImageSide);
    // A run of a hart from before --max-objects ran every scene.
    settings.maxObjects = read.has("max_objects") ? read.count("max_objects", static_cast<unsigned>(kMaxSceneObjects)) : 0;
    // A run of a hart from before --motion stood still.
    settings.motion = read.has("motion") ? read.number("motion", 0.0, kMaxFlagFloat) : 0.0;
    // 0: the flag left out, the default grid (a run of a hart from before --csg-cells too).
    settings.csgCells = read.has("csg_cells") ? read.count("csg_cells", kCsgGridCellsMax) : 0;
    settings.device = read.text("device");
    settings.validation = read.flag("validation") || o.validation;
    settings.out = dir.string();
    for (const nlohmann::json& c : results["cases"]) finished.cases.push_back(c);
    return *run;
}

void checkFinishedCases(const std::filesystem::path& dir, const FinishedCases& finished) {
    const std::filesystem::path jsonPath = dir / "results.json";
    for (std::size_t i = 0; i < finished.cases.size(); ++i) {
        const nlohmann::json& c = finished.cases[i];
        for (const BenchCsvColumn& column : benchCsvColumns()) {
            const nlohmann::json* value = benchCsvValue(c, column);
            if (value == nullptr || value->is_structured()) {
                badResume(jsonPath, "cases[" + std::to_string(i) + "] (" + c.at("id").get<std::string>() + "): " + column.field() + ": " +
                                        (value ? "expected a single value" : "missing") + ", which results.csv needs (not written by this hart)");
            }
        }
    }
}

} // namespace hart
