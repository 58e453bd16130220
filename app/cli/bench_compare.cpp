#include "cli/bench_compare.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <stdexcept>
#include <string_view>

#include "util/text_file.h"

namespace hart {
namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& problem) {
    throw std::runtime_error(source + ": " + where + ": " + problem);
}

const Json& requiredField(const Json& object, const char* name, const std::string& source, const std::string& where) {
    const auto it = object.find(name);
    if (it == object.end()) fail(source, where.empty() ? name : where + "." + name, "missing");
    return *it;
}

double readNumber(const Json& value, const std::string& source, const std::string& where) {
    if (!value.is_number()) fail(source, where, std::string("expected a number, got ") + value.type_name());
    return value.get<double>();
}

BenchCaseResults readCase(const Json& c, const std::string& source, const std::string& where) {
    if (!c.is_object()) fail(source, where, std::string("expected an object, got ") + c.type_name());
    BenchCaseResults out;
    const Json& id = requiredField(c, "id", source, where);
    if (!id.is_string() || id.get<std::string>().empty()) fail(source, where + ".id", "expected a non-empty string");
    out.id = id.get<std::string>();
    if (const auto gpu = c.find("gpu"); gpu != c.end()) {
        if (!gpu->is_object()) fail(source, where + ".gpu", std::string("expected an object, got ") + gpu->type_name());
        out.medianMs = readNumber(requiredField(*gpu, "median_ms", source, where + ".gpu"), source, where + ".gpu.median_ms");
    }
    const Json& counters = requiredField(c, "counters", source, where);
    if (!counters.is_object() || counters.empty()) fail(source, where + ".counters", "expected an object of numbers");
    for (const auto& [name, value] : counters.items()) out.counters[name] = readNumber(value, source, where + ".counters." + name);
    return out;
}

// Pixel counts may move by a few pixels (a grazing ray); hit_ratio is one of them over the image.
double allowedChange(const std::string& name, double oldValue, const BenchCaseResults& oldCase, const BenchCompareTolerance& t) {
    const double pixels = static_cast<double>(t.pixels);
    if (name == "pixels" || name.ends_with("_pixels")) return pixels;
    if (const auto it = oldCase.counters.find("pixels"); name == "hit_ratio" && it != oldCase.counters.end() && it->second > 0.0) {
        return pixels / it->second;
    }
    return t.relative * std::fabs(oldValue);
}

std::string printed(const char* format, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

std::string padded(std::string text, std::size_t width, bool right) {
    if (text.size() < width) text.insert(right ? 0 : text.size(), width - text.size(), ' ');
    return text;
}

// One counter the old file has: both values, the change absolute and relative, and the verdict.
std::string changeLine(const CounterChange& c) {
    const double before = c.oldValue.value();
    std::string line = "    " + padded(c.name, 26, false) + padded(printed("%.7g", before), 14, true) + " -> ";
    if (!c.newValue) return line + padded("(missing)", 14, true) + "  BEYOND TOLERANCE: the new file lacks it\n";
    const double delta = *c.newValue - before;
    line += padded(printed("%.7g", *c.newValue), 14, true) + "  " + printed("%+.4g", delta);
    if (before != 0.0) line += " (" + printed("%+.3f", 100.0 * delta / std::fabs(before)) + "%)";
    else line += delta != 0.0 ? " (from 0)" : " (+0.000%)";
    return line + (c.beyondTolerance ? "  BEYOND TOLERANCE\n" : "\n");
}

std::string toleranceText(const BenchCompareTolerance& t) {
    return printed("%g", t.relative * 100.0) + "% relative, pixel counts +-" + std::to_string(t.pixels);
}

} // namespace

BenchResultsFile parseBenchResults(const Json& document, const std::string& source) {
    if (!document.is_object()) fail(source, "top level", std::string("expected an object, got ") + document.type_name());
    const Json& cases = requiredField(document, "cases", source, "");
    if (!cases.is_array()) fail(source, "cases", std::string("expected an array, got ") + cases.type_name());
    BenchResultsFile out{.source = source, .cases = {}};
    std::set<std::string> ids;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string where = "cases[" + std::to_string(i) + "]";
        out.cases.push_back(readCase(cases[i], source, where));
        if (!ids.insert(out.cases.back().id).second) fail(source, where + ".id", "duplicate id " + out.cases.back().id);
    }
    return out;
}

Json loadJsonFile(const std::filesystem::path& path) {
    const std::string text = readTextFile(path);
    try {
        return Json::parse(text);
    } catch (const Json::exception& error) {
        std::string_view message = error.what();
        if (const auto tagEnd = message.find("] "); message.starts_with("[json.exception.") && tagEnd != std::string_view::npos) {
            message.remove_prefix(tagEnd + 2);
        }
        throw std::runtime_error(path.string() + ": not valid JSON: " + std::string(message));
    }
}

BenchResultsFile loadBenchResults(const std::filesystem::path& path) { return parseBenchResults(loadJsonFile(path), path.string()); }

std::size_t BenchComparison::regressions() const {
    std::size_t n = 0;
    for (const CaseComparison& c : cases) {
        for (const CounterChange& change : c.counters) n += change.beyondTolerance ? 1 : 0;
    }
    return n;
}

BenchComparison compareBenchResults(const BenchResultsFile& oldRun, const BenchResultsFile& newRun, const BenchCompareTolerance& t) {
    std::map<std::string, const BenchCaseResults*> oldById;
    for (const BenchCaseResults& c : oldRun.cases) oldById[c.id] = &c;

    BenchComparison out;
    std::set<std::string> matched;
    for (const BenchCaseResults& n : newRun.cases) {
        const auto found = oldById.find(n.id);
        if (found == oldById.end()) {
            out.onlyNew.push_back(n.id);
            continue;
        }
        const BenchCaseResults& o = *found->second;
        matched.insert(n.id);
        CaseComparison c{.id = n.id, .timeRatio = std::nullopt, .counters = {}};
        if (o.medianMs && n.medianMs && *o.medianMs > 0.0) c.timeRatio = *n.medianMs / *o.medianMs;
        std::set<std::string> names;
        for (const auto& [name, value] : o.counters) names.insert(name);
        for (const auto& [name, value] : n.counters) names.insert(name);
        for (const std::string& name : names) {
            CounterChange change{.name = name, .oldValue = std::nullopt, .newValue = std::nullopt, .beyondTolerance = false};
            if (const auto it = o.counters.find(name); it != o.counters.end()) change.oldValue = it->second;
            if (const auto it = n.counters.find(name); it != n.counters.end()) change.newValue = it->second;
            if (change.oldValue) {
                change.beyondTolerance = !change.newValue ||
                    std::fabs(*change.newValue - *change.oldValue) > allowedChange(name, *change.oldValue, o, t);
            }
            c.counters.push_back(change);
        }
        out.cases.push_back(std::move(c));
    }
    for (const BenchCaseResults& o : oldRun.cases) {
        if (!matched.contains(o.id)) out.onlyOld.push_back(o.id);
    }
    return out;
}

std::string formatComparison(const BenchComparison& comparison, const BenchCompareTolerance& tolerance, bool verbose) {
    std::string text;
    double logRatioSum = 0.0;
    std::size_t timed = 0;
    std::set<std::string> unpinnedAnywhere; // quiet: the counters some case's old record lacks, named once
    for (const CaseComparison& c : comparison.cases) {
        text += c.id + ": time new/old " + (c.timeRatio ? printed("%.3f", *c.timeRatio) : std::string("n/a (a file without gpu.median_ms)")) + "\n";
        if (c.timeRatio && *c.timeRatio > 0.0) {
            logRatioSum += std::log(*c.timeRatio);
            ++timed;
        }
        std::string unpinned; // counters the old file lacks (a counters-only file, an older hart): one line
        for (const CounterChange& change : c.counters) {
            if (!change.oldValue) {
                unpinned += (unpinned.empty() ? "" : ", ") + change.name;
                unpinnedAnywhere.insert(change.name);
            } else if (verbose || !change.newValue || *change.newValue != *change.oldValue) {
                text += changeLine(change);
            }
        }
        if (verbose && !unpinned.empty()) text += "    not in the old file: " + unpinned + "\n";
    }
    if (!verbose && !unpinnedAnywhere.empty()) {
        std::string names;
        for (const std::string& name : unpinnedAnywhere) names += (names.empty() ? "" : ", ") + name;
        text += "not in the old file, so not compared: " + names + "\n";
    }
    for (const std::string& id : comparison.onlyOld) text += "only in old: " + id + "\n";
    for (const std::string& id : comparison.onlyNew) text += "only in new: " + id + "\n";
    if (timed > 0) {
        text += "time new/old: geometric mean " + printed("%.3f", std::exp(logRatioSum / static_cast<double>(timed))) + " over " +
                std::to_string(timed) + " case(s) (reported, never a failure)\n";
    }
    text += std::to_string(comparison.cases.size()) + " case(s) compared, " + std::to_string(comparison.regressions()) +
            " counter regression(s) beyond tolerance (" + toleranceText(tolerance) + "), " +
            std::to_string(comparison.onlyOld.size()) + " case(s) only in old, " + std::to_string(comparison.onlyNew.size()) +
            " only in new\n";
    return text;
}

int reportComparison(const BenchResultsFile& oldRun, const BenchResultsFile& newRun, const BenchCompareTolerance& tolerance,
                     bool verbose) {
    const BenchComparison comparison = compareBenchResults(oldRun, newRun, tolerance);
    std::printf("hart bench: comparing %s (new) with %s (old)\n%s", newRun.source.c_str(), oldRun.source.c_str(),
                formatComparison(comparison, tolerance, verbose).c_str());
    std::fflush(stdout);
    if (comparison.cases.empty()) {
        std::fprintf(stderr, "hart: no case in common between %s (%zu case(s)) and %s (%zu case(s)): nothing was compared\n",
                     newRun.source.c_str(), newRun.cases.size(), oldRun.source.c_str(), oldRun.cases.size());
        return 1;
    }
    const std::size_t regressions = comparison.regressions();
    if (regressions == 0) return 0;
    std::string first;
    for (const CaseComparison& c : comparison.cases) {
        for (const CounterChange& change : c.counters) {
            if (change.beyondTolerance && first.empty()) first = c.id + " " + change.name;
        }
    }
    std::fprintf(stderr, "hart: %zu counter regression(s) beyond tolerance (%s) in %s against %s, first %s\n", regressions,
                 toleranceText(tolerance).c_str(), newRun.source.c_str(), oldRun.source.c_str(), first.c_str());
    return 3;
}

} // namespace hart
